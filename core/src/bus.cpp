#include "wallslam/bus.hpp"

#include <lcm/lcm.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "wallslam/error.hpp"

namespace wallslam::core {

void throw_count_mismatch(const char* type, const char* field) {
  throw std::logic_error(std::string(type) + ": length field of '" + field +
                         "' does not match its contents");
}

// Writes LCM event logs (the format lcm-logger writes and lcm-logplayer reads).
class LcmLogWriter {
 public:
  LcmLogWriter(const std::string& path, std::function<int64_t()> stamp)
      : log_(lcm_eventlog_create(path.c_str(), "w")), stamp_(std::move(stamp)) {
    if (!log_) throw InputError(SourceLocation{path}, "cannot create LCM log file");
  }
  ~LcmLogWriter() {
    if (log_) lcm_eventlog_destroy(log_);
  }
  void write(const std::string& channel, const uint8_t* data, std::size_t size) {
    lcm_eventlog_event_t ev{};
    ev.eventnum = next_++;
    ev.timestamp = stamp_();
    ev.channellen = static_cast<int32_t>(channel.size());
    ev.datalen = static_cast<int32_t>(size);
    ev.channel = const_cast<char*>(channel.c_str());
    ev.data = const_cast<uint8_t*>(data);
    lcm_eventlog_write_event(log_, &ev);
  }

 private:
  lcm_eventlog_t* log_;
  std::function<int64_t()> stamp_;
  int64_t next_ = 0;
};

struct BusSubscriber {
  Bus::Handler handler;
  Bus::AnyHandler any;
  std::string channel;  // exact name; empty with `any`: every channel

  bool hears(const std::string& c) const { return static_cast<bool>(any) || channel == c; }
  void deliver(const char* c, const uint8_t* data, std::size_t size) const {
    if (handler) handler(data, size);
    if (any) any(c, data, size);
  }
};

static void lcm_dispatch(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  static_cast<BusSubscriber*>(user)->deliver(channel, static_cast<const uint8_t*>(rbuf->data), rbuf->data_size);
}

bool is_supported_transport(const std::string& url) {
  for (const char* scheme : {"memq://", "udpm://", "tcpq://"})
    if (url.rfind(scheme, 0) == 0) return true;
  return false;
}

namespace {

// tcpq://HOST:PORT needs an LCM TCP server. LCM's own client, finding none,
// retries and then aborts the process in select() on a closed socket, so the
// server is looked for here first, with a bounded wait.
void require_tcpq_server(const std::string& url, const std::string& origin) {
  std::string rest = url.substr(std::string("tcpq://").size());
  rest = rest.substr(0, rest.find('?'));
  const auto colon = rest.rfind(':');
  const std::string host = colon == std::string::npos || rest.empty() ? "127.0.0.1" : rest.substr(0, colon);
  const std::string port = colon == std::string::npos ? "7700" : rest.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || !found)
    throw InputError(SourceLocation{origin}, "tcpq:// host '" + host + "' port '" + port + "' cannot be resolved");
  bool reached = false;
  for (addrinfo* a = found; a && !reached; a = a->ai_next) {
    const int fd = socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK, a->ai_protocol);
    if (fd < 0) continue;
    if (connect(fd, a->ai_addr, a->ai_addrlen) == 0) reached = true;
    else if (errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      int err = 0;
      socklen_t len = sizeof err;
      reached = poll(&p, 1, 2000) == 1 && getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) == 0 && err == 0;
    }
    close(fd);
  }
  freeaddrinfo(found);
  if (!reached)
    throw InputError(SourceLocation{origin}, "no LCM TCP server answers at " + host + ":" + port +
                                                 " (tcpq:// needs one running there; on one machine udpm://...?ttl=0 "
                                                 "needs none)");
}

// LCM keeps 30 messages per subscription by default and drops the rest
// unheard; a node answering one message with hundreds (a repair's pose
// corrections) would lose most of them across processes. Runs go in lock
// step, so what waits in a queue is bounded by one step's messages.
void keep_every_message(lcm_subscription_t* subscription) {
  if (subscription) lcm_subscription_set_queue_capacity(subscription, 0);
}

}  // namespace

Bus::Bus(const std::string& url, const std::string& origin) : url_(url), origin_(origin) {
  in_process_ = url.rfind("memq://", 0) == 0;
  if (!is_supported_transport(url))
    throw InputError(SourceLocation{origin},
                     "unsupported transport '" + url + "': expected memq://, udpm://... or tcpq://...");
  tcpq_ = url.rfind("tcpq://", 0) == 0;
  if (in_process_) return;
  if (tcpq_) require_tcpq_server(url, origin);
  lcm_ = lcm_create(url.c_str());
  if (!lcm_)
    throw InputError(SourceLocation{origin}, "LCM could not open transport '" + url +
                                                 "' (for udpm on one machine use ?ttl=0 and "
                                                 "make sure the loopback has a multicast route)");
}

Bus::~Bus() {
  if (lcm_) lcm_destroy(lcm_);
}

void Bus::publish(const std::string& channel, const void* data, std::size_t size) {
  check_connected();
  if (in_process_) {
    const auto* bytes = static_cast<const uint8_t*>(data);
    std::vector<uint8_t> copy;
    if (!spare_.empty()) {
      copy = std::move(spare_.back());
      spare_.pop_back();
    }
    copy.assign(bytes, bytes + size);
    queue_.push_back(QueuedMessage{channel, std::move(copy)});
    ++published_;
    return;
  }
  if (lcm_publish(lcm_, channel.c_str(), data, static_cast<unsigned>(size)) != 0)
    throw std::runtime_error("LCM failed to publish on " + channel + " (" + url_ + ")");
  ++published_;
}

void Bus::subscribe(const std::string& channel, Handler handler) {
  auto sub = std::make_unique<BusSubscriber>(BusSubscriber{std::move(handler), nullptr, channel});
  // LCM takes a regular expression; channel names are plain words here.
  if (!in_process_) keep_every_message(lcm_subscribe(lcm_, channel.c_str(), lcm_dispatch, sub.get()));
  subscribers_.push_back(std::move(sub));
  routes_.clear();
}

void Bus::subscribe_all(AnyHandler handler) {
  auto sub = std::make_unique<BusSubscriber>(BusSubscriber{nullptr, std::move(handler), ""});
  if (!in_process_) keep_every_message(lcm_subscribe(lcm_, ".*", lcm_dispatch, sub.get()));
  subscribers_.push_back(std::move(sub));
  routes_.clear();
}

void Bus::check_connected() const {
  // LCM's tcpq client closes its socket when the server goes, and then
  // aborts the process in select(); say what happened instead.
  if (tcpq_ && lcm_get_fileno(lcm_) < 0)
    throw std::runtime_error("lost the connection to the LCM TCP server (" + url_ + ")");
}

std::shared_ptr<const std::vector<BusSubscriber*>> Bus::route(const std::string& channel) {
  auto [it, added] = routes_.try_emplace(channel);
  if (added) {
    auto subs = std::make_shared<std::vector<BusSubscriber*>>();
    for (const auto& sub : subscribers_)
      if (sub->hears(channel)) subs->push_back(sub.get());
    it->second = std::move(subs);
  }
  return it->second;
}

// One queued message to its subscribers. Taken off the queue first: a
// handler may publish (onto the queue's end) or subscribe (which resets the
// routes).
void Bus::deliver_queued() {
  QueuedMessage m = std::move(queue_.front());
  queue_.pop_front();
  const auto subs = route(m.channel);
  for (const BusSubscriber* sub : *subs) sub->deliver(m.channel.c_str(), m.data.data(), m.data.size());
  spare_.push_back(std::move(m.data));
}

std::size_t Bus::drain() {
  check_connected();
  std::size_t n = 0;
  if (in_process_) {
    while (!queue_.empty()) {
      if (++n > kMaxMessagesPerDrain) throw_runaway();
      deliver_queued();
    }
    delivered_ += n;
    return n;
  }
  // Over a network transport, wait a moment of quiet so that messages this
  // process just sent itself have arrived.
  const int quiet_ms = in_process_ ? 0 : 2;
  while (lcm_handle_timeout(lcm_, quiet_ms) > 0)
    if (++n > kMaxMessagesPerDrain) throw_runaway();
  delivered_ += n;
  return n;
}

// Which channel keeps going is only looked up once the drain has run away
// (one more message, watched): publishing and delivering pay nothing for it.
void Bus::throw_runaway() {
  std::string channel = "?";
  if (in_process_) {
    channel = queue_.front().channel;
  } else {
    lcm_subscription_t* watch = lcm_subscribe(
        lcm_, ".*", [](const lcm_recv_buf_t*, const char* c, void* out) { *static_cast<std::string*>(out) = c; },
        &channel);
    lcm_handle_timeout(lcm_, 0);
    lcm_unsubscribe(lcm_, watch);
  }
  throw InputError(SourceLocation{origin_}, "messages keep coming without a source step (" +
                                                std::to_string(kMaxMessagesPerDrain) + " delivered, still on channel '" +
                                                channel + "'): a loop of channels whose nodes answer every message?");
}

bool Bus::handle(int timeout_ms) {
  check_connected();
  if (in_process_) {
    // Nothing comes in from elsewhere: no message queued is no message.
    if (queue_.empty()) return false;
    deliver_queued();
    ++delivered_;
    return true;
  }
  const bool got = lcm_handle_timeout(lcm_, timeout_ms) > 0;
  if (got) ++delivered_;
  return got;
}

void Bus::record(const std::string& path, std::function<int64_t()> stamp) {
  recorder_ = std::make_unique<LcmLogWriter>(path, std::move(stamp));
  LcmLogWriter* rec = recorder_.get();
  subscribe_all([rec](const std::string& channel, const uint8_t* data, std::size_t size) {
    rec->write(channel, data, size);
  });
}

}  // namespace wallslam::core
