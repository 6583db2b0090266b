#pragma once
// The motion between two scans as an arc: distance s along the path, heading
// change dtheta. The end point in the start frame is
//   dx = s sin(dtheta) / dtheta,   dy = s (1 - cos(dtheta)) / dtheta,
// and the 3x3 covariance of (dx, dy, dtheta) follows from the variances of s
// and dtheta (independent) through the Jacobian, plus sideways slip
// perpendicular to the chord.

#include <Eigen/Core>

#include "wallslam/geometry/pose2.hpp"

namespace wallslam::filters {

struct ArcMotion {
  double dx = 0, dy = 0, dtheta = 0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

// The odometry's own displacement `d` minus the arc of its path length and
// turn, in the start frame: zero for encoders that roll along an arc; the
// sideways steps of a base that slipped or a log that re-anchored its
// odometry otherwise.
Eigen::Vector2d off_arc_offset(const geometry::Pose2& d, double path);

ArcMotion arc_motion(double distance, double dtheta, double var_distance, double var_dtheta,
                     double var_lateral);

}  // namespace wallslam::filters
