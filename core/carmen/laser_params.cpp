#include "laser_params.hpp"

#include <array>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::carmen {

namespace {

using geometry::kPi;

constexpr std::array kUsedNames = {
    "laser_front_laser_fov",         "laser_rear_laser_fov",
    "laser_front_laser_resolution",  "laser_rear_laser_resolution",
    "laser_front_laser_max_range",   "laser_rear_laser_max_range",
    "laser_front_laser_maxrange",    "laser_rear_laser_maxrange",
    "robot_front_laser_max",         "robot_rear_laser_max",
    "robot_frontlaser_offset",       "robot_rearlaser_offset",
    "robot_frontlaser_side_offset",  "robot_rearlaser_side_offset",
    "robot_frontlaser_angular_offset", "robot_rearlaser_angular_offset",
};

std::string side_word(LaserSide side) { return side == LaserSide::front ? "front" : "rear"; }

// CARMEN 0.7 writes the FOV in degrees (180), older logs in radians (3.14159).
double fov_radians(double value) { return value > 2 * kPi + 1e-6 ? geometry::deg2rad(value) : value; }

}  // namespace

bool LaserParams::is_used(std::string_view name) {
  for (const char* used : kUsedNames)
    if (name == used) return true;
  return false;
}

void LaserParams::set(std::string_view name, double value) { values_[std::string(name)] = value; }

std::optional<double> LaserParams::get(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

BeamFan LaserParams::fan(LaserSide side, int beams) const {
  if (beams < 2) return {};
  const std::string laser = "laser_" + side_word(side) + "_laser_";
  double fov = kPi;
  if (const auto f = get(laser + "fov")) {
    fov = fov_radians(*f);
  } else if (const auto res = get(laser + "resolution")) {
    fov = (beams - 1) * geometry::deg2rad(*res);
  }
  return {-fov / 2, fov / (beams - 1)};
}

SensorOffset LaserParams::mount(LaserSide side) const {
  const std::string robot = "robot_" + side_word(side) + "laser_";
  const double forward = get(robot + "offset").value_or(0.0);
  const double side_offset = get(robot + "side_offset").value_or(0.0);
  const auto angular = get(robot + "angular_offset");
  const bool stated = get(robot + "offset") || get(robot + "side_offset") || angular;
  if (side == LaserSide::front) return {forward, side_offset, 0.0, angular.value_or(0.0), stated};
  // CARMEN 0.7 gives the rear laser's full mount, its angular offset being
  // about pi. Older CARMEN only gives a distance behind the centre and
  // turns the laser by pi implicitly (localize: x + offset * cos(theta + pi)).
  if (angular && std::abs(geometry::wrap_angle(*angular - kPi)) < 0.1)
    return {forward, side_offset, 0.0, geometry::wrap_angle(*angular), stated};
  return {-forward, -side_offset, 0.0, geometry::wrap_angle(kPi + angular.value_or(0.0)), stated};
}

std::optional<double> LaserParams::max_range(LaserSide side) const {
  const std::string s = side_word(side);
  if (const auto m = get("laser_" + s + "_laser_max_range")) return m;
  if (const auto m = get("laser_" + s + "_laser_maxrange")) return m;
  return get("robot_" + s + "_laser_max");
}

}  // namespace wallslam::carmen
