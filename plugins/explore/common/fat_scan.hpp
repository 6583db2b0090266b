#pragma once
// Fat scans (paper §VI): how far the robot could drive in a direction along a
// corridor `width` wide free of every remembered return, the robot frame's
// obstacles being the laser and sonar memories.

#include <Eigen/Core>
#include <vector>

namespace wallslam::explore {

using Vec2 = Eigen::Vector2d;

// Free length of the corridor of `width` from the robot along `bearing`
// (rad, robot frame), at most `max_length`.
double fat_scan(const std::vector<Vec2>& obstacles, double bearing, double width, double max_length);

// Fat scans every `step` rad all the way round: [k] is bearing -pi + k*step.
std::vector<double> fat_scans(const std::vector<Vec2>& obstacles, double width, double max_length, double step);

}  // namespace wallslam::explore
