// RawlogReader: the rawlog decoded in a child process, its observations sent
// back over a pipe as frames, so that a record MRPT's deserialiser cannot
// survive (a null pointer followed, gigabytes asked for by a corrupted length)
// ends the reading with an error naming that record instead of ending the run.
//
// Frames, child to parent, in this machine's byte order:
//   'R' byte offset, bytes of the file read, counts so far (before MRPT
//       reads the record)
//   'O' kind, label, utime, record, frame, LCM-encoded message
//   'E' where, problem (the decoder's InputError)
//   'Z' counts (the end of the rawlog)
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <vector>

#include "rawlog_decoder.hpp"
#include "wallslam/error.hpp"
#include "wallslam/mrpt/rawlog.hpp"

namespace wallslam::mrpt_io {

using core::InputError;
using core::SourceLocation;

namespace fs = std::filesystem;

namespace {

constexpr uint64_t kGiB = uint64_t{1} << 30;
// No message a rawlog record gives is near this; a bigger frame means the
// pipe is out of step.
constexpr uint32_t kMaxFrameBytes = uint32_t{1} << 30;

class FrameWriter {
 public:
  explicit FrameWriter(int fd) : fd_(fd) {}
  template <class T>
  void put(const T& value) {
    bytes(&value, sizeof value);
  }
  void put_string(const std::string& s) {
    put(static_cast<uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const char*>(data);
    buffer_.insert(buffer_.end(), p, p + n);
    if (buffer_.size() >= (1u << 16)) flush();
  }
  void flush() {
    std::size_t done = 0;
    while (done < buffer_.size()) {
      const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) _exit(0);  // the reader has gone: nobody to decode for
      done += static_cast<std::size_t>(n);
    }
    buffer_.clear();
  }

 private:
  int fd_;
  std::vector<char> buffer_;
};

class FrameReader {
 public:
  explicit FrameReader(int fd) : fd_(fd) {}
  // False when the pipe ends before n bytes.
  bool bytes(void* out, std::size_t n) {
    auto* p = static_cast<char*>(out);
    while (n > 0) {
      if (pos_ == end_ && !fill()) return false;
      const std::size_t k = std::min(n, end_ - pos_);
      std::memcpy(p, buffer_.data() + pos_, k);
      pos_ += k;
      p += k;
      n -= k;
    }
    return true;
  }
  template <class T>
  bool get(T& value) {
    return bytes(&value, sizeof value);
  }
  bool get_string(std::string& s) {
    uint32_t n = 0;
    if (!get(n) || n > kMaxFrameBytes) return false;
    s.resize(n);
    return bytes(s.data(), n);
  }

 private:
  bool fill() {
    for (;;) {
      const ssize_t n = ::read(fd_, buffer_.data(), buffer_.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      pos_ = 0;
      end_ = static_cast<std::size_t>(n);
      return true;
    }
  }
  int fd_;
  std::vector<char> buffer_ = std::vector<char>(1u << 16);
  std::size_t pos_ = 0, end_ = 0;
};

void put_observation(FrameWriter& out, const RawlogObservation& o) {
  std::vector<char> payload;
  std::visit(
      [&](const auto& m) {
        payload.resize(static_cast<std::size_t>(m.getEncodedSize()));
        m.encode(payload.data(), 0, static_cast<int>(payload.size()));
      },
      o.data);
  out.put('O');
  out.put(static_cast<uint8_t>(o.data.index()));
  out.put_string(o.label);
  out.put(o.utime);
  out.put(static_cast<uint64_t>(o.record));
  out.put(static_cast<uint64_t>(o.frame));
  out.put(static_cast<uint32_t>(payload.size()));
  out.bytes(payload.data(), payload.size());
}

// The message of variant alternative `kind`, decoded from its LCM bytes.
template <std::size_t I = 0>
bool decode_payload(std::size_t kind, const std::vector<char>& bytes, ObservationData& out) {
  if constexpr (I < std::variant_size_v<ObservationData>) {
    if (kind != I) return decode_payload<I + 1>(kind, bytes, out);
    std::variant_alternative_t<I, ObservationData> m;
    if (m.decode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0) return false;
    out = std::move(m);
    return true;
  } else {
    return false;
  }
}

// The address space the child may grow by: the budget on top of what it
// already maps (a sanitizer's shadow memory included).
void limit_memory() {
  uint64_t mapped_pages = 0;
  std::ifstream("/proc/self/statm") >> mapped_pages;
  const uint64_t page = static_cast<uint64_t>(sysconf(_SC_PAGE_SIZE));
  rlimit limit{};
  limit.rlim_cur = limit.rlim_max = mapped_pages * page + rawlog_decoder_memory_budget();
  setrlimit(RLIMIT_AS, &limit);
}

// A sanitizer's death callback, when the process has one (a fuzzer's).
extern "C" void __sanitizer_set_death_callback(void (*)(void)) __attribute__((weak));

// The child dies quietly: its death is the reader's to report, not the
// parent's crash handlers' (a fuzzer would take it for a crash of its own).
void quiet_crash_handlers() {
  if (&__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
  for (const int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) signal(sig, SIG_DFL);
}

[[noreturn]] void run_decoder(const fs::path& file, int fd, pid_t parent) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(0);
  quiet_crash_handlers();
  // An interrupt is the reader's to handle; it ends the child when it is done.
  signal(SIGINT, SIG_IGN);
  signal(SIGTERM, SIG_DFL);
  signal(SIGPIPE, SIG_DFL);
  limit_memory();
  FrameWriter out(fd);
  try {
    detail::RawlogDecoder decoder(file);
    decoder.on_record = [&](uint64_t offset) {
      out.put('R');
      out.put(offset);
      out.put(decoder.file_bytes_read());
      out.put(decoder.counts());
      // Sent before MRPT reads the record: if that kills the child, the
      // reader knows the record, and has every observation before it.
      out.flush();
    };
    RawlogObservation o;
    while (decoder.next(o)) put_observation(out, o);
    out.put('Z');
    out.put(decoder.counts());
  } catch (const InputError& e) {
    out.put('E');
    out.put_string(e.location().where);
    out.put_string(e.problem());
  } catch (const std::exception& e) {
    out.put('E');
    out.put_string("");
    out.put_string(std::string("cannot read rawlog: ") + e.what());
  }
  out.flush();
  _exit(0);
}

std::string describe_end(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = sigabbrev_np(sig);
    return std::string("MRPT's deserialiser died reading it (SIG") + (name ? name : std::to_string(sig)) + ")";
  }
  if (WIFEXITED(status)) return "MRPT's deserialiser died reading it (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  return "MRPT's deserialiser died reading it";
}

}  // namespace

uint64_t rawlog_decoder_memory_budget() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  const uint64_t half = pages > 0 && page > 0 ? static_cast<uint64_t>(pages) * static_cast<uint64_t>(page) / 2 : 4 * kGiB;
  return std::min(half, kGiB / 4);
}

struct RawlogReader::Impl {
  pid_t child = -1;
  int fd = -1;
  std::unique_ptr<FrameReader> in;
  uint64_t offset = 0;  // of the record the decoder is on
  uint64_t file_bytes_read = 0, file_size = 0;
  bool finished = false;

  void reap(int* status) {
    int s = 0;
    if (child > 0) {
      while (waitpid(child, &s, 0) < 0 && errno == EINTR) {
      }
    }
    child = -1;
    if (status) *status = s;
  }
  ~Impl() {
    if (child > 0) kill(child, SIGKILL);
    reap(nullptr);
    if (fd >= 0) close(fd);
  }
};

RawlogReader::RawlogReader(const fs::path& file) : file_(file), impl_(std::make_unique<Impl>()) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(SourceLocation(file.string()), "no such rawlog file");
  if (!std::ifstream(file, std::ios::binary)) throw InputError(SourceLocation(file.string()), "cannot open rawlog");
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw InputError(SourceLocation(file.string()), std::string("cannot start the rawlog decoder: ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) {
    close(fds[0]);
    close(fds[1]);
    throw InputError(SourceLocation(file.string()), std::string("cannot start the rawlog decoder: ") + std::strerror(errno));
  }
  if (child == 0) {
    close(fds[0]);
    run_decoder(file, fds[1], parent);
  }
  close(fds[1]);
  impl_->child = child;
  impl_->fd = fds[0];
  impl_->file_size = fs::file_size(file, ec);
  impl_->in = std::make_unique<FrameReader>(fds[0]);
}

RawlogReader::~RawlogReader() = default;

double RawlogReader::fraction_read() const {
  if (impl_->finished) return 1.0;
  if (impl_->file_size == 0) return 0.0;
  return std::min(1.0, static_cast<double>(impl_->file_bytes_read) / static_cast<double>(impl_->file_size));
}

void RawlogReader::fail_with_decoder_status() {
  if (impl_->child > 0) kill(impl_->child, SIGKILL);
  int status = 0;
  impl_->reap(&status);
  impl_->finished = true;
  const std::string where =
      "record " + std::to_string(counts_.records) + " (byte " + std::to_string(impl_->offset) + ")";
  throw InputError(SourceLocation(file_.string(), 0, 0, where), "corrupt rawlog record: " + describe_end(status));
}

bool RawlogReader::next(RawlogObservation& out) {
  if (impl_->finished) return false;
  FrameReader& in = *impl_->in;
  for (;;) {
    char tag = 0;
    if (!in.get(tag)) fail_with_decoder_status();
    if (tag == 'R') {
      if (!in.get(impl_->offset) || !in.get(impl_->file_bytes_read) || !in.get(counts_)) fail_with_decoder_status();
    } else if (tag == 'O') {
      uint8_t kind = 0;
      uint64_t record = 0, frame = 0;
      uint32_t size = 0;
      if (!in.get(kind) || !in.get_string(out.label) || !in.get(out.utime) || !in.get(record) || !in.get(frame) ||
          !in.get(size) || size > kMaxFrameBytes)
        fail_with_decoder_status();
      std::vector<char> payload(size);
      if (!in.bytes(payload.data(), size) || !decode_payload(kind, payload, out.data)) fail_with_decoder_status();
      out.record = record;
      out.frame = frame;
      return true;
    } else if (tag == 'E') {
      std::string where, problem;
      if (!in.get_string(where) || !in.get_string(problem)) fail_with_decoder_status();
      impl_->reap(nullptr);
      impl_->finished = true;
      throw InputError(SourceLocation(file_.string(), 0, 0, where), problem);
    } else if (tag == 'Z') {
      if (!in.get(counts_)) fail_with_decoder_status();
      impl_->reap(nullptr);
      impl_->finished = true;
      impl_->file_bytes_read = impl_->file_size;
      return false;
    } else {
      fail_with_decoder_status();
    }
  }
}

}  // namespace wallslam::mrpt_io
