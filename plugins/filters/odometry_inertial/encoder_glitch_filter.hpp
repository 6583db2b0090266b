#pragma once
// Encoder glitches: an odometry reading that jumps further than the base can
// have moved since the one before (a slipping encoder count, a bit error) is
// taken for a glitch. The jump is replaced by the step before it (the base
// keeps its speed over one reading) and the difference is taken off this and
// every later reading, so the odometry's cumulative pose carries no trace of
// it.

#include <cstdint>

#include "wallslam/geometry/pose2.hpp"

namespace wallslam::filters {

struct EncoderGlitchOptions {
  double max_speed = 1.0;     // m/s, the base's (the robot profile's)
  double speed_factor = 2.0;  // a step longer than this times max_speed * dt (+ margin) is a jump; 0: off
  double margin = 0.05;       // m
  double max_interval = 1.0;  // s: after a longer gap nothing is judged
};

class EncoderGlitchFilter {
 public:
  explicit EncoderGlitchFilter(EncoderGlitchOptions options) : options_(options) {}

  // The reading at `utime` with the jumps so far taken out; `speed` is the
  // reading's own speed (m/s) when it has one, else 0. Sets `jumped` when this
  // reading was a jump.
  geometry::Pose2 correct(int64_t utime, const geometry::Pose2& raw, double speed, bool& jumped);

  int64_t jumps() const { return jumps_; }
  double removed_m() const { return removed_m_; }

 private:
  EncoderGlitchOptions options_;
  bool have_last_ = false;
  int64_t last_utime_ = 0;
  double last_x_ = 0, last_y_ = 0;        // the last raw reading
  double step_x_ = 0, step_y_ = 0;        // the last corrected step
  double offset_x_ = 0, offset_y_ = 0;    // jumps so far, in the odometry frame
  int64_t jumps_ = 0;
  double removed_m_ = 0;
};

}  // namespace wallslam::filters
