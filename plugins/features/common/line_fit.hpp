#pragma once
// Lines in normal form, rho = x cos(alpha) + y sin(alpha) with rho >= 0, their
// least-squares fit to points with a covariance, and their image under a
// linear map of the plane (the tilt).

#include <Eigen/Core>
#include <vector>

namespace wallslam::features {

using Vec2 = Eigen::Vector2d;

struct Line {
  double rho = 0, alpha = 0;
  Vec2 normal() const;
  Vec2 direction() const;  // normal rotated +90 deg: along-line
  double distance(const Vec2& p) const;  // signed, positive away from the origin
  double along(const Vec2& p) const;     // coordinate along the direction
  Vec2 project(const Vec2& p) const;
  // Same line with rho >= 0 and alpha wrapped to (-pi, pi].
  static Line normalized(double rho, double alpha);
};

struct LineFit {
  Line line;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();  // of (rho, alpha)
  double residual_std = 0;  // m
  int points = 0;
};

// Total least squares through the points; the covariance is that of the fit
// with per-point noise sigma = max(noise_floor, residual spread):
//   var(rho) = s^2 / n + t_c^2 s^2 / S_tt,  var(alpha) = s^2 / S_tt,
//   cov(rho, alpha) = t_c s^2 / S_tt,
// with t_c the along-line coordinate of the centroid and S_tt the spread of
// the points along the line.
LineFit fit_line(const std::vector<Vec2>& points, double noise_floor);

// The image of line `l` (and its covariance) under q = A p.
LineFit map_line(const LineFit& l, const Eigen::Matrix2d& a);

}  // namespace wallslam::features
