#include "motion_model.hpp"

#include <cmath>

namespace wallslam::filters {

namespace {

// sin(t)/t and (1 - cos t)/t with their derivatives, stable near t = 0.
struct ArcTerms {
  double c, s, dc, ds;
};

ArcTerms arc_terms(double t) {
  if (std::abs(t) < 1e-4) {
    const double t2 = t * t;
    return {1 - t2 / 6, t / 2 - t * t2 / 24, -t / 3, 0.5 - t2 / 8};
  }
  const double sn = std::sin(t), cs = std::cos(t);
  return {sn / t, (1 - cs) / t, (t * cs - sn) / (t * t), (t * sn - (1 - cs)) / (t * t)};
}

}  // namespace

ArcMotion arc_motion(double distance, double dtheta, double var_distance, double var_dtheta,
                     double var_lateral) {
  const ArcTerms a = arc_terms(dtheta);
  ArcMotion m;
  m.dx = distance * a.c;
  m.dy = distance * a.s;
  m.dtheta = dtheta;
  Eigen::Matrix<double, 3, 2> j;
  j << a.c, distance * a.dc,  //
      a.s, distance * a.ds,   //
      0, 1;
  const Eigen::Matrix2d q = Eigen::Vector2d(var_distance, var_dtheta).asDiagonal();
  m.covariance = j * q * j.transpose();
  // Sideways slip: perpendicular to the chord.
  const Eigen::Vector2d n(-std::sin(dtheta / 2), std::cos(dtheta / 2));
  m.covariance.topLeftCorner<2, 2>() += var_lateral * n * n.transpose();
  return m;
}

Eigen::Vector2d off_arc_offset(const geometry::Pose2& d, double path) {
  const ArcMotion a = arc_motion(path, d.theta, 0, 0, 0);
  return {d.x - a.dx, d.y - a.dy};
}

}  // namespace wallslam::filters
