#pragma once
// What the caller decides about a log that the log itself does not say.

#include <optional>

namespace wallslam::carmen {

struct CarmenReadOptions {
  // Max range of FLASER/RLASER lasers when no PARAM gives one: a SICK LMS's
  // 81.9 m (its 8191 cm "no return" code lands at 81.91 m).
  double max_range_default = 81.9;
  // Forces the max range of every laser, over PARAMs and RAWLASER fields.
  std::optional<double> max_range;
  // Height of the laser above the ground (m); CARMEN logs never state it.
  double laser_height = 0.0;
  // Override the front laser's mount (FLASER, RAWLASER1, ROBOTLASER1).
  std::optional<double> laser_x, laser_y, laser_yaw;
};

}  // namespace wallslam::carmen
