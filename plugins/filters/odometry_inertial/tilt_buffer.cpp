#include "tilt_buffer.hpp"

#include <algorithm>

namespace wallslam::filters {

void TiltBuffer::add(int64_t utime, double pitch, double roll) {
  if (!samples_.empty() && utime <= samples_.back().utime) return;
  samples_.push_back({utime, {pitch, roll}});
}

TiltBuffer::Tilt TiltBuffer::at(int64_t utime) const {
  if (samples_.empty()) return {};
  if (utime <= samples_.front().utime) return samples_.front().tilt;
  if (utime >= samples_.back().utime) return samples_.back().tilt;
  const auto hi = std::lower_bound(samples_.begin(), samples_.end(), utime,
                                   [](const Sample& s, int64_t t) { return s.utime < t; });
  const auto lo = hi - 1;
  const double u = double(utime - lo->utime) / double(hi->utime - lo->utime);
  return {lo->tilt.pitch + u * (hi->tilt.pitch - lo->tilt.pitch), lo->tilt.roll + u * (hi->tilt.roll - lo->tilt.roll)};
}

void TiltBuffer::prune_before(int64_t utime) {
  while (samples_.size() > 2 && samples_[1].utime < utime) samples_.pop_front();
}

}  // namespace wallslam::filters
