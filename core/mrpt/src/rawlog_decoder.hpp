#pragma once
// A rawlog decoded by MRPT's deserialiser in the calling process. Private to
// libwallslam_mrpt: users read rawlogs through RawlogReader, which runs this
// decoder in a child process.

#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>

#include "wallslam/mrpt/rawlog.hpp"

namespace mrpt::obs {
class CObservationOdometry;
}

namespace wallslam::mrpt_io::detail {

class RawlogDecoder {
 public:
  // Throws InputError if the file cannot be opened.
  explicit RawlogDecoder(const std::filesystem::path& file);
  ~RawlogDecoder();

  // The next observation in file order; false at the end. A corrupt or
  // truncated record throws InputError naming the record and byte offset.
  bool next(RawlogObservation& out);

  // Called with a record's byte offset before MRPT reads it (its index is
  // counts().records), so that whoever watches knows where a decoder that
  // dies was.
  std::function<void(uint64_t offset)> on_record;

  const RawlogCounts& counts() const { return counts_; }
  // Bytes of the file (compressed or not) consumed so far, read-ahead
  // included: how far through the file the decoding is.
  uint64_t file_bytes_read() const;

 private:
  struct Impl;
  bool read_record();
  std::filesystem::path file_;
  std::unique_ptr<Impl> impl_;
  std::deque<RawlogObservation> pending_;
  std::shared_ptr<mrpt::obs::CObservationOdometry> pending_odometry_;
  RawlogCounts counts_;
  std::size_t frame_ = 0;
};

}  // namespace wallslam::mrpt_io::detail
