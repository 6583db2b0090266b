#pragma once
// What the laser should see of the map from a pose, with Jacobians
// (ALGORITHMS §2, §5). The robot's state is the planar pose (x, y, theta);
// pitch and roll come from the inertial unit and are not estimated. The
// laser is mounted at `mount` (x, y, z, yaw) on the robot.
//
// A map point P seen in the laser's (tilted) scan plane is
//   q = M (P - L),  M = Rot(-yaw_mount) M0(pitch, roll) Rot(-theta),
//   L = (x, y) + Rot(theta) o(pitch, roll),  o = mount's horizontal offset.
// A wall is the line through its two endpoints' images; a point landmark is
// seen by range and bearing in the level plane.

#include <Eigen/Core>

namespace wallslam::filters {

using Vec2 = Eigen::Vector2d;

struct SensorGeometry {
  double mount_x = 0, mount_y = 0, mount_z = 0, mount_yaw = 0;  // on the robot
  double pitch = 0, roll = 0;                                   // of the robot, at the scan
};

// The scan-plane image q of a world point and its Jacobians.
struct PointImage {
  Vec2 q;
  Eigen::Matrix<double, 2, 3> dq_dpose;
  Eigen::Matrix2d dq_dpoint;
};
PointImage point_image(const Eigen::Vector3d& pose, const Vec2& point, const SensorGeometry& s);

// Wall (rho, alpha), rho >= 0, of the line through p0 and p1; Jacobian
// columns: pose (3), p0 (2), p1 (2).
struct WallPrediction {
  Eigen::Vector2d z;  // rho, alpha
  Eigen::Matrix<double, 2, 7> jacobian;
  Vec2 image[2];      // the two points in the scan plane (as point_image)
  bool valid = true;  // false for degenerate walls (coincident ends)
};
WallPrediction predict_wall(const Eigen::Vector3d& pose, const Vec2& p0, const Vec2& p1, const SensorGeometry& s);

// Bearing of a point in the scan plane; Jacobian columns: pose (3), point (2).
struct BearingPrediction {
  double bearing = 0;
  Eigen::Matrix<double, 1, 5> jacobian;
};
BearingPrediction predict_bearing(const Eigen::Vector3d& pose, const Vec2& point, const SensorGeometry& s);

// Range and bearing of a landmark from a sensor at (sx, sy, syaw) on the
// robot, in the level plane; Jacobian columns: pose (3), point (2).
struct RangeBearingPrediction {
  Eigen::Vector2d z;
  Eigen::Matrix<double, 2, 5> jacobian;
};
RangeBearingPrediction predict_range_bearing(const Eigen::Vector3d& pose, const Vec2& point, double sx, double sy,
                                             double syaw);

// Where a scan-plane point lies in the world (the inverse of point_image),
// with its Jacobians: for initialising new map points.
struct PointPlacement {
  Vec2 point;
  Eigen::Matrix<double, 2, 3> dpoint_dpose;
  Eigen::Matrix2d dpoint_dq;
};
PointPlacement place_point(const Eigen::Vector3d& pose, const Vec2& q, const SensorGeometry& s);

}  // namespace wallslam::filters
