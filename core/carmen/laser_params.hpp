#pragma once
// What the PARAM records of a CARMEN log say about its front and rear
// lasers: beam fan, mount on the robot, max range. FLASER/RLASER lines carry
// only ranges, so their geometry comes from here (see README "Geometry").

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "carmen_records.hpp"

namespace wallslam::carmen {

enum class LaserSide { front, rear };

struct BeamFan {
  double angle_min = 0;        // rad, first beam
  double angle_increment = 0;  // rad, counter-clockwise
};

class LaserParams {
 public:
  // True for the PARAM names this reader uses (their values must be numbers).
  static bool is_used(std::string_view name);
  void set(std::string_view name, double value);

  // n beams: first at -FOV/2, aperture (n-1) x resolution = FOV, where FOV is
  // laser_<side>_laser_fov (rad; degrees when above 2 pi), else (n-1) x
  // laser_<side>_laser_resolution (deg), else pi.
  BeamFan fan(LaserSide side, int beams) const;
  // robot_<side>laser_offset / _side_offset / _angular_offset; the rear
  // laser faces backwards (see README for the two CARMEN conventions).
  SensorOffset mount(LaserSide side) const;
  // laser_<side>_laser_max_range (or _maxrange), else robot_<side>_laser_max.
  std::optional<double> max_range(LaserSide side) const;

 private:
  std::optional<double> get(std::string_view name) const;
  std::map<std::string, double, std::less<>> values_;
};

}  // namespace wallslam::carmen
