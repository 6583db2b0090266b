// MRPT's deserialiser at work on a rawlog, in this process: the decoding
// behind RawlogReader, which runs it in a child process so that a record
// MRPT cannot survive costs the record, not the run.
#include "rawlog_decoder.hpp"

#include <mrpt/io/CStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/serialization/CArchive.h>

#include <zlib.h>

#include <algorithm>
#include <optional>
#include <string>
#include <new>

#include "wallslam/error.hpp"
#include "wallslam/mrpt/convert.hpp"

namespace wallslam::mrpt_io::detail {

using core::InputError;
using core::SourceLocation;

namespace fs = std::filesystem;
using namespace mrpt::obs;

static std::string trim_message(std::string m) {
  while (!m.empty() && (m.front() == ' ' || m.front() == '\t')) m.erase(m.begin());
  return m.size() > 160 ? m.substr(0, 160) + "..." : m;
}

// MRPT exception texts span several lines (banner, call stack, message);
// keep the message.
static std::string exception_message(const std::string& s) {
  std::string best;
  std::size_t start = 0;
  while (start <= s.size()) {
    std::size_t nl = s.find('\n', start);
    if (nl == std::string::npos) nl = s.size();
    std::string line = s.substr(start, nl - start);
    const bool banner = line.rfind("====", 0) == 0;
    const bool detail = line.rfind("Location:", 0) == 0 || line.rfind("Call stack", 0) == 0 ||
                        line.rfind("[", 0) == 0 || line.find(".cpp:") != std::string::npos;
    if (line.rfind("Message:", 0) == 0) return trim_message(line.substr(8));
    if (!line.empty() && !banner && !detail && best.empty()) best = line;
    start = nl + 1;
  }
  return best.empty() ? std::string("unreadable data") : trim_message(best);
}

// A rawlog as a stream for MRPT's deserializer, gzip-compressed or not.
// zlib reads both; unlike MRPT's own gz stream it lets a truncated file yield
// every record before the cut, and says that it was truncated.
class GzReadStream : public mrpt::io::CStream {
 public:
  bool open(const std::string& file) {
    gz_ = gzopen(file.c_str(), "rb");
    if (gz_) gzbuffer(gz_, 1 << 16);
    return gz_ != nullptr;
  }
  ~GzReadStream() override {
    if (gz_) gzclose(gz_);
  }
  size_t Read(void* buffer, size_t count) override {
    auto* out = static_cast<uint8_t*>(buffer);
    size_t done = std::min(count, lookahead_.size());
    std::copy_n(lookahead_.begin(), done, out);
    lookahead_.erase(0, done);
    done += read_file(out + done, count - done);
    position_ += done;
    return done;
  }
  // The next `count` bytes (fewer at the end of the data), left to be read.
  std::string peek(size_t count) {
    if (lookahead_.size() < count) {
      std::string more(count - lookahead_.size(), '\0');
      more.resize(read_file(more.data(), more.size()));
      lookahead_ += more;
    }
    return lookahead_.substr(0, count);
  }
  size_t Write(const void*, size_t) override { return 0; }
  uint64_t Seek(int64_t, mrpt::io::CStream::TSeekOrigin) override { return position_; }
  uint64_t getTotalBytesCount() const override { return 0; }
  uint64_t getPosition() const override { return position_; }
  // True once no byte is left (peeks one byte ahead).
  bool at_end() {
    if (!lookahead_.empty()) return false;
    if (at_end_) return true;
    const int c = gzgetc(gz_);
    if (c < 0) {
      int err = Z_OK;
      gzerror(gz_, &err);
      truncated_ = err == Z_BUF_ERROR;
      corrupt_ = err != Z_OK && err != Z_BUF_ERROR;
      at_end_ = true;
      return true;
    }
    gzungetc(c, gz_);
    return false;
  }
  bool truncated() const { return truncated_; }
  bool corrupt() const { return corrupt_; }
  uint64_t file_bytes_read() const {
    const auto n = gzoffset(gz_);
    return n > 0 ? static_cast<uint64_t>(n) : 0;
  }

 private:
  size_t read_file(void* buffer, size_t count) {
    size_t done = 0;
    auto* out = static_cast<uint8_t*>(buffer);
    while (done < count && !at_end_) {
      const unsigned chunk = static_cast<unsigned>(std::min<size_t>(count - done, 1u << 30));
      const int n = gzread(gz_, out + done, chunk);
      if (n <= 0) {
        int err = Z_OK;
        gzerror(gz_, &err);
        truncated_ = n < 0 || err == Z_BUF_ERROR;
        corrupt_ = n < 0 && err != Z_BUF_ERROR;
        at_end_ = true;
        break;
      }
      done += static_cast<size_t>(n);
    }
    return done;
  }

  gzFile gz_ = nullptr;
  std::string lookahead_;  // read from the file, not yet by MRPT
  uint64_t position_ = 0;
  bool at_end_ = false, truncated_ = false, corrupt_ = false;
};

// A record that holds other objects (a sensory frame its observations, an
// action collection its actions) says first how many: MRPT makes room for
// that many before reading one. Real frames hold a few; a corrupted count of
// millions is refused here, before MRPT spends the memory budget on it
// (within the budget, that took 35 s under AddressSanitizer; fuzzing found it).
constexpr uint32_t kMaxObjectsPerRecord = 65536;
static std::optional<std::string> implausible_count(const std::string& head) {
  if (head.empty() || !(static_cast<uint8_t>(head[0]) & 0x80)) return std::nullopt;
  const std::size_t name_length = static_cast<uint8_t>(head[0]) & 0x7F;
  if (head.size() < 1 + name_length + 1 + 4) return std::nullopt;
  const std::string name = head.substr(1, name_length);
  if (name != "CSensoryFrame" && name != "CActionCollection") return std::nullopt;
  uint32_t count = 0;
  for (int i = 3; i >= 0; --i) count = (count << 8) | static_cast<uint8_t>(head[1 + name_length + 1 + i]);
  if (count <= kMaxObjectsPerRecord) return std::nullopt;
  return "corrupt rawlog record: a " + name + " of " + std::to_string(count) + " objects (at most " +
         std::to_string(kMaxObjectsPerRecord) + ")";
}

struct RawlogDecoder::Impl {
  GzReadStream in;
  mrpt::poses::CPose2D odometry;  // integral of the action increments
  bool has_odometry = false;
  int64_t last_utime = 0;
};

RawlogDecoder::RawlogDecoder(const fs::path& file) : file_(file), impl_(std::make_unique<Impl>()) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(SourceLocation(file.string()), "no such rawlog file");
  if (!impl_->in.open(file.string()))
    throw InputError(SourceLocation(file.string()), "cannot open rawlog");
}

RawlogDecoder::~RawlogDecoder() = default;

uint64_t RawlogDecoder::file_bytes_read() const { return impl_->in.file_bytes_read(); }

static bool convert_observation(const CObservation::Ptr& obs, ObservationData& out) {
  if (auto s = std::dynamic_pointer_cast<CObservation2DRangeScan>(obs)) out = to_msg(*s);
  else if (auto o = std::dynamic_pointer_cast<CObservationOdometry>(obs)) out = to_msg(*o);
  else if (auto i = std::dynamic_pointer_cast<CObservationIMU>(obs)) out = to_msg(*i);
  else if (auto r = std::dynamic_pointer_cast<CObservationRange>(obs)) out = to_msg(*r);
  else if (auto b = std::dynamic_pointer_cast<CObservationBearingRange>(obs)) out = to_msg(*b);
  else return false;
  return true;
}

bool RawlogDecoder::read_record() {
  const uint64_t offset = impl_->in.getPosition();
  const auto where = [&] {
    return SourceLocation(file_.string(), 0, 0,
                          "record " + std::to_string(counts_.records) + " (byte " + std::to_string(offset) + ")");
  };
  if (impl_->in.at_end()) {
    if (impl_->in.truncated()) throw InputError(where(), "compressed rawlog is truncated");
    if (impl_->in.corrupt()) throw InputError(where(), "compressed rawlog is corrupt");
    if (counts_.records == 0) throw InputError(where(), "empty rawlog: no records");
    return false;
  }
  if (on_record) on_record(offset);
  // The longest class name (127 characters), its version and a count.
  if (const auto bad = implausible_count(impl_->in.peek(1 + 127 + 1 + 4))) throw InputError(where(), *bad);
  mrpt::serialization::CSerializable::Ptr object;
  try {
    auto archive = mrpt::serialization::archiveFrom(impl_->in);
    object = archive.ReadObject();
  } catch (const mrpt::serialization::CExceptionEOF&) {
    throw InputError(where(), impl_->in.corrupt() ? "compressed rawlog is corrupt"
                                                  : "rawlog ends in the middle of a record (truncated file)");
  } catch (const std::bad_alloc&) {
    throw InputError(where(), "corrupt rawlog record: a length field asks for more memory than a record may use");
  } catch (const std::exception& e) {
    if (impl_->in.at_end() && !impl_->in.corrupt())
      throw InputError(where(), "rawlog ends in the middle of a record (truncated file)");
    throw InputError(where(), "corrupt rawlog record: " + exception_message(e.what()));
  }
  if (!object) throw InputError(where(), "corrupt rawlog record: empty object");
  const std::size_t record = counts_.records++;
  auto push = [&](const CObservation::Ptr& obs) {
    RawlogObservation o;
    if (!convert_observation(obs, o.data)) {
      ++counts_.unsupported;
      return;
    }
    o.label = obs->sensorLabel;
    o.record = record;
    o.frame = counts_.format == RawlogFormat::ObservationsOnly ? record : frame_;
    if (valid_time(obs->timestamp)) {
      o.utime = to_utime(obs->timestamp);
    } else {
      o.utime = impl_->last_utime;
      ++counts_.untimed;
    }
    impl_->last_utime = std::max(impl_->last_utime, o.utime);
    std::visit([&](auto& m) { m.utime = o.utime; }, o.data);
    pending_.push_back(std::move(o));
  };

  if (auto obs = std::dynamic_pointer_cast<CObservation>(object)) {
    if (counts_.format == RawlogFormat::Unknown) counts_.format = RawlogFormat::ObservationsOnly;
    push(obs);
  } else if (auto actions = std::dynamic_pointer_cast<CActionCollection>(object)) {
    counts_.format = RawlogFormat::ActionsSensoryFrames;
    // The odometry reading of this step: integrate the increment. Its time is
    // the action's, or (when the action has none) that of the frame after it.
    for (const auto& a : *actions) {
      auto move = std::dynamic_pointer_cast<CActionRobotMovement2D>(a.get_ptr());
      if (!move) continue;
      const bool from_odometry = move->estimationMethod == CActionRobotMovement2D::emOdometry;
      if (!from_odometry && !move->poseChange)
        throw InputError(where(), "corrupt rawlog record: a robot movement without its pose change");
      const mrpt::poses::CPose2D increment =
          from_odometry ? move->rawOdometryIncrementReading : move->poseChange->getMeanVal();
      impl_->odometry = impl_->odometry + increment;
      impl_->has_odometry = true;
      auto odo = CObservationOdometry::Create();
      odo->odometry = impl_->odometry;
      odo->timestamp = move->timestamp;
      odo->sensorLabel = "ODOMETRY";
      if (valid_time(move->timestamp)) push(odo);
      else pending_odometry_ = odo;
      break;
    }
  } else if (auto frame = std::dynamic_pointer_cast<CSensoryFrame>(object)) {
    counts_.format = RawlogFormat::ActionsSensoryFrames;
    if (pending_odometry_) {
      // Timestamp it with the earliest observation of the frame.
      mrpt::Clock::time_point t{};
      for (const auto& obs : *frame)
        if (valid_time(obs->timestamp) && (!valid_time(t) || obs->timestamp < t)) t = obs->timestamp;
      pending_odometry_->timestamp = t;
      push(pending_odometry_);
      pending_odometry_.reset();
    }
    for (const auto& obs : *frame) push(obs);
    ++frame_;
  } else {
    ++counts_.unsupported;
  }
  return true;
}

bool RawlogDecoder::next(RawlogObservation& out) {
  while (pending_.empty()) {
    if (!read_record()) {
      if (pending_odometry_) {
        RawlogObservation o;
        o.label = "ODOMETRY";
        o.record = counts_.records;
        o.frame = frame_;
        o.utime = impl_->last_utime;
        msgs::odometry_t m = to_msg(*pending_odometry_);
        m.utime = o.utime;
        o.data = m;
        pending_odometry_.reset();
        pending_.push_back(std::move(o));
        continue;
      }
      return false;
    }
  }
  out = std::move(pending_.front());
  pending_.pop_front();
  return true;
}

}  // namespace wallslam::mrpt_io::detail
