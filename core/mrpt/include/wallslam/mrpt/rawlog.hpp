#pragma once
// MRPT rawlogs in and out, in terms of the bus messages.
//
// Both rawlog formats are read: observations-only (a stream of CObservation
// objects) and actions/sensory-frames (CActionCollection and CSensoryFrame
// pairs, whose odometry increments are integrated into an odometry pose).
// Written rawlogs are observations-only and uncompressed, so that the same
// data give the same bytes.
//
// MRPT's deserialiser trusts the bytes it reads (a corrupted length field asks
// for tens of gigabytes; a corrupted class name leaves a null pointer that it
// then follows), so the reader runs it in a child process with a memory
// budget: whatever a record does to the decoder, the reader reports the record
// and byte offset as corrupt and every observation before it has been handed
// over.

#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>

#include "wallslam/messages.hpp"

namespace wallslam::mrpt_io {

namespace msgs = core::msgs;

using ObservationData = std::variant<msgs::laser_scan_t, msgs::odometry_t, msgs::imu_t,
                                     msgs::sonar_ring_t, msgs::landmark_observations_t>;

struct RawlogObservation {
  std::string label;  // MRPT sensor label ("LASER", "ODOMETRY", ...)
  int64_t utime = 0;
  ObservationData data;
  std::size_t record = 0;  // 0-based index of the rawlog object it came from
  // 0-based index of the step: the sensory frame (and the action before it)
  // in the actions/sensory-frames format, the record otherwise.
  std::size_t frame = 0;
};

enum class RawlogFormat { Unknown, ObservationsOnly, ActionsSensoryFrames };

// What a reading has met so far.
struct RawlogCounts {
  RawlogFormat format = RawlogFormat::Unknown;
  std::size_t records = 0;      // records read
  std::size_t unsupported = 0;  // objects of kinds the bus has no message for (images, GPS, ...)
  std::size_t untimed = 0;      // records with no valid timestamp, given one from their neighbours
};

class RawlogReader {
 public:
  // Throws InputError if the file cannot be opened.
  explicit RawlogReader(const std::filesystem::path& file);
  RawlogReader(const RawlogReader&) = delete;
  RawlogReader& operator=(const RawlogReader&) = delete;
  ~RawlogReader();

  // The next observation in file order; false at the end. A corrupt or
  // truncated record throws InputError naming the record and byte offset.
  bool next(RawlogObservation& out);

  RawlogFormat format() const { return counts_.format; }
  std::size_t records_read() const { return counts_.records; }
  std::size_t unsupported() const { return counts_.unsupported; }
  std::size_t untimed() const { return counts_.untimed; }
  // How far through the file the reading is, in [0, 1] (by bytes of the
  // file, so also for a compressed one); 1 at the end.
  double fraction_read() const;

 private:
  struct Impl;
  [[noreturn]] void fail_with_decoder_status();
  std::filesystem::path file_;
  std::unique_ptr<Impl> impl_;
  RawlogCounts counts_;
};

// The most memory (bytes) the decoding of a rawlog may take, beyond what the
// process had when the reader started: half the machine's memory, at most
// 256 MiB (a record of a 3-D lidar or a camera pair takes a few MB; a budget
// of 1 GiB made a corrupted length cost seconds to refuse).
uint64_t rawlog_decoder_memory_budget();

class RawlogWriter {
 public:
  explicit RawlogWriter(const std::filesystem::path& file);  // throws InputError
  ~RawlogWriter();
  void write(const msgs::laser_scan_t& scan, const std::string& label = "LASER");
  void write(const msgs::odometry_t& odometry, const std::string& label = "ODOMETRY");
  void write(const msgs::imu_t& imu, const std::string& label = "IMU");
  void write(const msgs::sonar_ring_t& sonar, const std::string& label = "SONAR");
  void write(const msgs::landmark_observations_t& obs, const std::string& label = "LANDMARKS");
  void close();
  std::size_t written() const { return written_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t written_ = 0;
};

}  // namespace wallslam::mrpt_io
