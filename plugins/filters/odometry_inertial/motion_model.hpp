#pragma once
// The motion between two scans as an arc: distance s along the path, heading
// change dtheta. The end point in the start frame is
//   dx = s sin(dtheta) / dtheta,   dy = s (1 - cos(dtheta)) / dtheta,
// and the 3x3 covariance of (dx, dy, dtheta) follows from the variances of s
// and dtheta (independent) through the Jacobian, plus sideways slip
// perpendicular to the chord.

#include <Eigen/Core>

namespace wallslam::filters {

struct ArcMotion {
  double dx = 0, dy = 0, dtheta = 0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

ArcMotion arc_motion(double distance, double dtheta, double var_distance, double var_dtheta,
                     double var_lateral);

}  // namespace wallslam::filters
