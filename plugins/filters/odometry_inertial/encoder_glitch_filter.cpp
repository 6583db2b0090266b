#include "encoder_glitch_filter.hpp"

#include <algorithm>
#include <cmath>

namespace wallslam::filters {

geometry::Pose2 EncoderGlitchFilter::correct(int64_t utime, const geometry::Pose2& raw, double speed, bool& jumped) {
  jumped = false;
  const double dx = raw.x - last_x_, dy = raw.y - last_y_;
  const double dt = (utime - last_utime_) * 1e-6;
  if (have_last_ && options_.speed_factor > 0 && dt > 0 && dt <= options_.max_interval) {
    const double reach = options_.speed_factor * std::max(options_.max_speed, std::abs(speed)) * dt + options_.margin;
    if (std::hypot(dx, dy) > reach) {
      jumped = true;
      ++jumps_;
      offset_x_ += dx - step_x_;
      offset_y_ += dy - step_y_;
      removed_m_ += std::hypot(dx - step_x_, dy - step_y_);
    }
  }
  if (have_last_ && !jumped) {
    step_x_ = dx;
    step_y_ = dy;
  }
  have_last_ = true;
  last_utime_ = utime;
  last_x_ = raw.x;
  last_y_ = raw.y;
  geometry::Pose2 out = raw;
  out.x -= offset_x_;
  out.y -= offset_y_;
  return out;
}

}  // namespace wallslam::filters
