#include "line_fit.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::features {

Vec2 Line::normal() const { return {std::cos(alpha), std::sin(alpha)}; }
Vec2 Line::direction() const { return {-std::sin(alpha), std::cos(alpha)}; }
double Line::distance(const Vec2& p) const { return normal().dot(p) - rho; }
double Line::along(const Vec2& p) const { return direction().dot(p); }
Vec2 Line::project(const Vec2& p) const { return p - distance(p) * normal(); }

Line Line::normalized(double rho, double alpha) {
  if (rho < 0) {
    rho = -rho;
    alpha += geometry::kPi;
  }
  return {rho, geometry::wrap_angle(alpha)};
}

LineFit fit_line(const std::vector<Vec2>& points, double noise_floor) {
  LineFit f;
  f.points = static_cast<int>(points.size());
  if (points.size() < 2) return f;
  Vec2 c(0, 0);
  for (const auto& p : points) c += p;
  c /= double(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) scatter += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  const Vec2 n = eig.eigenvectors().col(0);  // smallest spread: the normal
  f.line = Line::normalized(n.dot(c), std::atan2(n.y(), n.x()));
  double sum2 = 0, s_tt = 0;
  const double t_c = f.line.along(c);
  const Vec2 normal = f.line.normal(), direction = f.line.direction();  // once, not per point
  for (const auto& p : points) {
    const double d = normal.dot(p) - f.line.rho;
    sum2 += d * d;
    const double t = direction.dot(p) - t_c;
    s_tt += t * t;
  }
  const double dof = std::max<std::size_t>(1, points.size() - 2);
  f.residual_std = std::sqrt(sum2 / double(dof));
  const double s2 = std::pow(std::max(noise_floor, f.residual_std), 2);
  s_tt = std::max(s_tt, 1e-12);
  const double var_alpha = s2 / s_tt;
  f.cov(0, 0) = s2 / double(points.size()) + t_c * t_c * var_alpha;
  f.cov(1, 1) = var_alpha;
  f.cov(0, 1) = f.cov(1, 0) = t_c * var_alpha;
  return f;
}

LineFit map_line(const LineFit& l, const Eigen::Matrix2d& a) {
  // p on the line: n.p = rho. With q = A p: (A^-T n).q = rho; normalize.
  auto image = [&](double rho, double alpha, double* out_rho, double* out_alpha) {
    const Vec2 m = a.inverse().transpose() * Vec2(std::cos(alpha), std::sin(alpha));
    const double k = m.norm();
    const Line r = Line::normalized(rho / k, std::atan2(m.y(), m.x()));
    *out_rho = r.rho;
    *out_alpha = r.alpha;
  };
  LineFit out = l;
  image(l.line.rho, l.line.alpha, &out.line.rho, &out.line.alpha);
  // Jacobian by central differences (the map is smooth and 2x2).
  Eigen::Matrix2d j;
  const double h = 1e-7;
  for (int c = 0; c < 2; ++c) {
    double rp, ap, rm, am;
    const double dr = c == 0 ? h : 0, da = c == 1 ? h : 0;
    image(l.line.rho + dr, l.line.alpha + da, &rp, &ap);
    image(l.line.rho - dr, l.line.alpha - da, &rm, &am);
    j(0, c) = (rp - rm) / (2 * h);
    j(1, c) = geometry::angle_diff(ap, am) / (2 * h);
  }
  out.cov = j * l.cov * j.transpose();
  return out;
}

}  // namespace wallslam::features
