#pragma once
// The records a CARMEN or DP-SLAM log holds, as the reader hands them over:
// odometry readings and laser scans, in file order, with their raw times
// untouched (the timeline repairs those).

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace wallslam::carmen {

// A raw time the line does not carry (DP-SLAM logs have none).
inline constexpr double kNoTime = std::numeric_limits<double>::quiet_NaN();

struct PlanarPose {
  double x = 0, y = 0, theta = 0;
};

// Where a laser sits on the robot; z comes from the options (logs never say).
struct SensorOffset {
  double x = 0, y = 0, z = 0, yaw = 0;
  // Whether the log (or the user) said where the laser sits: DP-SLAM logs
  // never do, nor a CARMEN log without the laser's mount PARAMs.
  bool stated = true;
};

struct Odometry {
  double x = 0, y = 0, theta = 0;  // m, m, rad: the pose the log states
  double tv = 0, rv = 0;           // m/s, rad/s as logged
  double raw_time = kNoTime;       // s, the ipc timestamp (logger's if that is unreadable)
  // Place value of the raw time's last printed digit ("21.0199" -> 1e-4,
  // "1.13486e+09" -> 1e4), so rounded times can be told from exact ones.
  double raw_time_resolution = kNoTime;
  int line = 0;
};

struct LaserScan {
  std::string type;              // FLASER, RLASER, RAWLASER1..4, ROBOTLASER1/2, DP-SLAM Laser
  std::vector<float> ranges;     // m; +inf: no return (at or beyond max_range); NaN: bad reading
  double angle_min = 0;          // rad, bearing of beam 0 in the sensor frame
  double angle_increment = 0;    // rad, counter-clockwise
  double max_range = 0;          // m
  SensorOffset sensor_offset;
  // FLASER/RLASER "x y theta", ROBOTLASER laser pose. In the corrected
  // logs this is the SLAM-corrected pose; in a live log it is odometry-based.
  std::optional<PlanarPose> reference_pose;
  // FLASER/RLASER "odom_x odom_y odom_theta", ROBOTLASER robot pose, DP-SLAM:
  // the Odometry line just before the Laser line.
  std::optional<PlanarPose> odometry_pose;
  double tv = 0, rv = 0;         // ROBOTLASER only
  double raw_time = kNoTime;
  double raw_time_resolution = kNoTime;
  int line = 0;
};

using Record = std::variant<Odometry, LaserScan>;

inline double raw_time_of(const Record& r) {
  return std::visit([](const auto& x) { return x.raw_time; }, r);
}
inline double raw_time_resolution_of(const Record& r) {
  return std::visit([](const auto& x) { return x.raw_time_resolution; }, r);
}
inline int line_of(const Record& r) {
  return std::visit([](const auto& x) { return x.line; }, r);
}

}  // namespace wallslam::carmen
