#pragma once
// The tilted laser plane (ALGORITHMS §5). The robot's attitude is
// R = Rz(yaw) Ry(pitch) Rx(roll); the laser scans the robot's x-y plane.
// A vertical wall at horizontal offset d = (dx, dy) from the laser meets the
// plane at in-plane coordinates q = M d, where
//   M(yaw, pitch, roll) = M0(pitch, roll) Rot(-yaw),
//   M0 = [[sec p, -tan p tan r], [0, sec r]].
// At zero tilt M is the plain rotation by -yaw.

#include <Eigen/Core>
#include <cmath>

namespace wallslam::geometry {

inline Eigen::Matrix2d rot2(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

// d/da of rot2(a).
inline Eigen::Matrix2d rot2_derivative(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix2d r;
  r << -s, -c, c, -s;
  return r;
}

inline Eigen::Matrix2d tilt_map(double pitch, double roll) {
  Eigen::Matrix2d m;
  m << 1.0 / std::cos(pitch), -std::tan(pitch) * std::tan(roll), 0.0, 1.0 / std::cos(roll);
  return m;
}

inline Eigen::Matrix2d tilt_map_inverse(double pitch, double roll) {
  const double cp = std::cos(pitch), cr = std::cos(roll);
  Eigen::Matrix2d m;
  m << cp, std::tan(pitch) * std::tan(roll) * cp * cr, 0.0, cr;
  return m;
}

inline Eigen::Matrix3d rotation_zyx(double yaw, double pitch, double roll) {
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cr = std::cos(roll), sr = std::sin(roll);
  Eigen::Matrix3d r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

// Horizontal offset of a sensor mounted at `mount` (robot frame) from the
// robot's origin, in the heading-aligned level frame: (Ry(p) Rx(r) m)_xy.
inline Eigen::Vector2d mount_horizontal_offset(const Eigen::Vector3d& mount, double pitch, double roll) {
  const Eigen::Vector3d o = rotation_zyx(0, pitch, roll) * mount;
  return {o.x(), o.y()};
}

// Height of the laser-plane point at in-plane coordinates (u, v) above the
// laser, for a plane tilted by (pitch, roll): z = e1.z u + e2.z v with e the
// columns of Ry(pitch) Rx(roll).
inline double plane_height(double u, double v, double pitch, double roll) {
  return -std::sin(pitch) * u + std::cos(pitch) * std::sin(roll) * v;
}

}  // namespace wallslam::geometry
