#pragma once
// Where the laser sits on the robot, from the log itself: a log that does
// not say (DP-SLAM's never do) is read with the laser on the turning axis,
// and one a few decimetres ahead of it then moves sideways, unmodelled,
// whenever the robot turns: the walls after every turn in place fail their
// gates by that much. In a turn in place the odometry barely moves while
// the laser's own motion, which two consecutive scans match, is the
// mount m swung by the turn: t_laser = t_robot + (R(phi) - I) m, linear in
// m. Every such pair of scans gives two equations; least squares over the
// pairs, once more without the outliers (a match that failed), and the
// mount is used only when it is clearly off the axis.

#include <Eigen/Core>
#include <vector>

#include "point_to_line_icp.hpp"

namespace wallslam::filters {

struct LaserMountOptions {
  double max_shift = 0.05;     // m: odometry translation between the two scans at most (a turn in place)
  double min_turn_deg = 5.0;   // the turn between them: at least (the mount's effect is m * turn)
  double max_turn_deg = 60.0;  // ... and at most (the scans must overlap)
  int min_pairs = 5;           // fewer: no estimate
  double min_offset = 0.05;    // m: a mount nearer the axis than this is taken to be on it
  double significance = 3.0;   // ... and one within this many sigmas of the axis too
  double outlier_factor = 3.0; // a pair this many times the median residual is left out
  double max_residual = 0.10;  // m: ... and so is one further than this
  IcpOptions icp;
};

// Two consecutive scans of a turn in place: their points (laser frame, in
// beam order) and the robot's odometry motion between them (x, y, theta of
// the second in the first's frame).
struct TurnPair {
  std::vector<Eigen::Vector2d> first, second;
  Eigen::Vector3d robot_motion = Eigen::Vector3d::Zero();
};

struct LaserMountEstimate {
  int pairs = 0;                               // turn pairs whose scans matched
  int used = 0;                                // of those, the ones the estimate rests on
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // m forward, m left of the turning axis
  Eigen::Vector2d sigma = Eigen::Vector2d::Zero();   // their standard deviations
  double rms_residual = 0;                     // m, of the used pairs
  bool significant = false;                    // clearly off the axis: to be used
};

LaserMountEstimate estimate_laser_mount(const std::vector<TurnPair>& pairs, const LaserMountOptions& options = {});

// Whether the odometry motion between two scans is a turn in place the
// estimate can use.
bool is_turn_in_place(const Eigen::Vector3d& robot_motion, const LaserMountOptions& options = {});

}  // namespace wallslam::filters
