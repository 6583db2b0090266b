#include <Eigen/LU>
#include <cmath>

#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/tilt.hpp"
#include "measurement_models.hpp"

namespace wallslam::filters {

namespace {

// The tilt part of M and the laser's offset, which do not depend on the state.
struct Fixed {
  Eigen::Matrix2d tilt;  // Rot(-yaw_mount) M0(pitch, roll)
  Vec2 offset;           // o in the heading-aligned frame
};

Fixed fixed_part(const SensorGeometry& s) {
  return {geometry::rot2(-s.mount_yaw) * geometry::tilt_map(s.pitch, s.roll),
          geometry::mount_horizontal_offset({s.mount_x, s.mount_y, s.mount_z}, s.pitch, s.roll)};
}

}  // namespace

PointImage point_image(const Eigen::Vector3d& pose, const Vec2& point, const SensorGeometry& s) {
  const Fixed f = fixed_part(s);
  const double th = pose.z();
  const Eigen::Matrix2d r = geometry::rot2(th), dr = geometry::rot2_derivative(th);
  const Eigen::Matrix2d r_inv = r.transpose();  // Rot(-theta)
  const Eigen::Matrix2d dr_inv = -geometry::rot2_derivative(-th);  // d/dtheta Rot(-theta)
  const Vec2 laser = pose.head<2>() + r * f.offset;
  const Vec2 d = point - laser;
  PointImage out;
  out.q = f.tilt * r_inv * d;
  out.dq_dpoint = f.tilt * r_inv;
  out.dq_dpose.leftCols<2>() = -f.tilt * r_inv;
  out.dq_dpose.col(2) = f.tilt * (dr_inv * d - r_inv * (dr * f.offset));
  return out;
}

WallPrediction predict_wall(const Eigen::Vector3d& pose, const Vec2& p0, const Vec2& p1, const SensorGeometry& s) {
  const PointImage a = point_image(pose, p0, s), b = point_image(pose, p1, s);
  WallPrediction w;
  w.image[0] = a.q;
  w.image[1] = b.q;
  const Vec2 d = b.q - a.q;
  const double len = d.norm();
  if (len < 1e-9) {
    w.valid = false;
    w.z.setZero();
    w.jacobian.setZero();
    return w;
  }
  // Normal of the line through q0, q1, turned so that rho >= 0.
  Vec2 n(-d.y() / len, d.x() / len);
  double sign = 1;
  if (n.dot(a.q) < 0) {
    n = -n;
    sign = -1;
  }
  const double rho = n.dot(a.q);
  const double alpha = std::atan2(n.y(), n.x());
  const Vec2 t(-n.y(), n.x());  // d n / d alpha
  // The unturned normal n0 = sign * n turns with d: d alpha = n0 . (dq1 - dq0) / len.
  const Eigen::RowVector2d dalpha_dq1 = (sign * n / len).transpose();
  const Eigen::RowVector2d dalpha_dq0 = -dalpha_dq1;
  // d rho = (t . q0) d alpha + n . d q0
  const double tq0 = t.dot(a.q);
  const Eigen::RowVector2d drho_dq0 = n.transpose() + tq0 * dalpha_dq0;
  const Eigen::RowVector2d drho_dq1 = tq0 * dalpha_dq1;
  w.z = Eigen::Vector2d(rho, alpha);
  Eigen::Matrix<double, 2, 2> dz_dq0, dz_dq1;
  dz_dq0 << drho_dq0, dalpha_dq0;
  dz_dq1 << drho_dq1, dalpha_dq1;
  w.jacobian.leftCols<3>() = dz_dq0 * a.dq_dpose + dz_dq1 * b.dq_dpose;
  w.jacobian.middleCols<2>(3) = dz_dq0 * a.dq_dpoint;
  w.jacobian.rightCols<2>() = dz_dq1 * b.dq_dpoint;
  return w;
}

BearingPrediction predict_bearing(const Eigen::Vector3d& pose, const Vec2& point, const SensorGeometry& s) {
  const PointImage a = point_image(pose, point, s);
  BearingPrediction b;
  b.bearing = std::atan2(a.q.y(), a.q.x());
  const Eigen::RowVector2d db_dq = Eigen::RowVector2d(-a.q.y(), a.q.x()) / std::max(1e-12, a.q.squaredNorm());
  b.jacobian.leftCols<3>() = db_dq * a.dq_dpose;
  b.jacobian.rightCols<2>() = db_dq * a.dq_dpoint;
  return b;
}

RangeBearingPrediction predict_range_bearing(const Eigen::Vector3d& pose, const Vec2& point, double sx, double sy,
                                             double syaw) {
  const double th = pose.z();
  const Eigen::Matrix2d r = geometry::rot2(th), dr = geometry::rot2_derivative(th);
  const Vec2 sensor = pose.head<2>() + r * Vec2(sx, sy);
  const Vec2 d = point - sensor;
  const double range = d.norm();
  RangeBearingPrediction p;
  p.z = Eigen::Vector2d(range, geometry::wrap_angle(std::atan2(d.y(), d.x()) - th - syaw));
  const Eigen::RowVector2d dr_dd = d.transpose() / std::max(1e-12, range);
  const Eigen::RowVector2d db_dd = Eigen::RowVector2d(-d.y(), d.x()) / std::max(1e-12, d.squaredNorm());
  const Vec2 dd_dth = -(dr * Vec2(sx, sy));
  p.jacobian << -dr_dd, dr_dd.dot(dd_dth), dr_dd,  //
      -db_dd, db_dd.dot(dd_dth) - 1.0, db_dd;
  return p;
}

PointPlacement place_point(const Eigen::Vector3d& pose, const Vec2& q, const SensorGeometry& s) {
  const Fixed f = fixed_part(s);
  const double th = pose.z();
  const Eigen::Matrix2d r = geometry::rot2(th), dr = geometry::rot2_derivative(th);
  const Eigen::Matrix2d tilt_inv = f.tilt.inverse();
  const Vec2 h = tilt_inv * q;  // heading-aligned horizontal offset from the laser
  PointPlacement out;
  out.point = pose.head<2>() + r * (f.offset + h);
  out.dpoint_dpose.leftCols<2>() = Eigen::Matrix2d::Identity();
  out.dpoint_dpose.col(2) = dr * (f.offset + h);
  out.dpoint_dq = r * tilt_inv;
  return out;
}

}  // namespace wallslam::filters
