#pragma once
// The message bus: LCM-encoded messages on named channels.
//
// memq:// (the default) is one process, one thread: published messages are
// queued and delivered by drain(), which the runner calls after every source
// step, so a run is deterministic. The bus keeps that queue itself, first in
// first out across channels, each message handed to its channel's
// subscribers in the order they subscribed (as LCM's memq provider does; that
// provider also writes, selects and reads a pipe for every message: half a
// million system calls on the 23-minute mock town drive). udpm:// and tcpq://
// are LCM's, and carry the same channels between processes (see runner.hpp
// for how a split run is coordinated).

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "wallslam/messages.hpp"

typedef struct _lcm_t lcm_t;

namespace wallslam::core {

class LcmLogWriter;
struct BusSubscriber;

// The LCM providers a Bus can open: memq://, udpm://... and tcpq://...
bool is_supported_transport(const std::string& url);

class Bus {
 public:
  using Handler = std::function<void(const uint8_t* data, std::size_t size)>;
  using AnyHandler =
      std::function<void(const std::string& channel, const uint8_t* data, std::size_t size)>;

  // Throws InputError (naming `origin`) when LCM rejects the URL.
  Bus(const std::string& url, const std::string& origin = "transport");
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  const std::string& url() const { return url_; }
  bool in_process() const { return in_process_; }

  void publish(const std::string& channel, const void* data, std::size_t size);

  template <class Msg>
  void publish_message(const std::string& channel, const Msg& msg) {
    check_array_counts(msg);
    const int size = msg.getEncodedSize();
    buffer_.resize(static_cast<std::size_t>(size));
    msg.encode(buffer_.data(), 0, size);
    publish(channel, buffer_.data(), buffer_.size());
  }

  // Exact channel name.
  void subscribe(const std::string& channel, Handler handler);
  // Every channel (recording, bridging).
  void subscribe_all(AnyHandler handler);

  // Delivers queued messages until none is left; returns how many. Throws
  // InputError (naming `origin`) when they do not stop coming: a step's
  // messages are a few dozen, so kMaxMessagesPerDrain means a loop that feeds
  // itself.
  static constexpr std::size_t kMaxMessagesPerDrain = 200000;
  std::size_t drain();
  // Waits up to timeout_ms for one message and delivers it; false on timeout.
  bool handle(int timeout_ms);

  // Writes every message to an LCM event log; `stamp` gives each event's time.
  void record(const std::string& path, std::function<int64_t()> stamp);

  uint64_t messages_published() const { return published_; }
  uint64_t messages_delivered() const { return delivered_; }

 private:
  struct QueuedMessage {
    std::string channel;
    std::vector<uint8_t> data;
  };
  [[noreturn]] void throw_runaway();
  void check_connected() const;
  void deliver_queued();
  std::shared_ptr<const std::vector<BusSubscriber*>> route(const std::string& channel);
  std::string url_, origin_;
  bool in_process_ = true, tcpq_ = false;
  lcm_t* lcm_ = nullptr;  // none for memq://
  std::vector<std::unique_ptr<BusSubscriber>> subscribers_;
  std::deque<QueuedMessage> queue_;                                       // memq://
  std::unordered_map<std::string, std::shared_ptr<const std::vector<BusSubscriber*>>> routes_;  // memq://
  std::vector<std::vector<uint8_t>> spare_;  // memq://: delivered messages' buffers, used again
  std::vector<uint8_t> buffer_;
  std::unique_ptr<LcmLogWriter> recorder_;
  uint64_t published_ = 0;
  uint64_t delivered_ = 0;
};

}  // namespace wallslam::core
