#include "reset_odometry_rule.hpp"

namespace wallslam::carmen {

namespace {

bool same_pose(const Odometry& o, const PlanarPose& p) { return o.x == p.x && o.y == p.y && o.theta == p.theta; }

bool is_origin(double x, double y, double theta) { return x == 0 && y == 0 && theta == 0; }

}  // namespace

bool ResetOdometryRule::is_reset(const Odometry& o) {
  const bool echo = scan_odometry_ && same_pose(o, *scan_odometry_);
  scan_odometry_.reset();
  if (echo) return true;
  if (is_origin(o.x, o.y, o.theta) && o.raw_time == 0 && was_elsewhere_) return true;
  saw_pose(o.x, o.y, o.theta);
  return false;
}

void ResetOdometryRule::saw_scan(const LaserScan& scan) {
  scan_odometry_ = scan.odometry_pose;
  if (scan.odometry_pose) saw_pose(scan.odometry_pose->x, scan.odometry_pose->y, scan.odometry_pose->theta);
}

void ResetOdometryRule::saw_pose(double x, double y, double theta) {
  if (!is_origin(x, y, theta)) was_elsewhere_ = true;
}

}  // namespace wallslam::carmen
