#pragma once
// Which odometry records are not odometry readings. Two kinds, both dropped:
//
//  1. The re-anchoring echo. A SLAM program that writes a corrected log
//     (GMapping's, for all five corrected logs of the SLAM benchmark) puts
//     after each scan an ODOM that repeats the scan's corrected odometry pose
//     with time 0 (aces, csail, edmonton, most of freiburg) or garbage
//     (freiburg 2.5e-91, orebro 6.979), then continues the odometry from that
//     pose. Rule: the first odometry record after a scan that carries an
//     odometry pose, when its x y theta equal that pose exactly. In a live log
//     this can only drop a standstill reading that repeats what the scan
//     already says, so nothing is lost.
//  2. The zero reset: an odometry record exactly 0 0 0 with raw time 0 after
//     the odometry had been elsewhere (a restarted base or a writer's
//     filler record). None of the shared logs has one; their leading runs of
//     0 0 0 (csail, aces) are readings at standstill and are kept.

#include <optional>

#include "carmen_records.hpp"

namespace wallslam::carmen {

class ResetOdometryRule {
 public:
  // Judges the next odometry record in file order.
  bool is_reset(const Odometry& odometry);
  // Tells the rule a scan came.
  void saw_scan(const LaserScan& scan);

 private:
  void saw_pose(double x, double y, double theta);

  std::optional<PlanarPose> scan_odometry_;  // of the last scan, until the next odometry record
  bool was_elsewhere_ = false;               // some odometry pose so far was not 0 0 0
};

}  // namespace wallslam::carmen
