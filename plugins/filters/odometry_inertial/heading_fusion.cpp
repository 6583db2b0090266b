#include "heading_fusion.hpp"

#include <algorithm>
#include <cmath>

namespace wallslam::filters {

double inertial_variance(const HeadingNoise& n, double dt) { return n.inertial_c0 + n.inertial_c1 * std::max(0.0, dt); }

double turn_coefficient(const HeadingNoise& n, double radius) {
  if (radius <= n.radius_sharp) return n.turn_sharp;
  if (radius >= n.radius_straight) return n.turn_straight;
  const double u = std::log(radius / n.radius_sharp) / std::log(n.radius_straight / n.radius_sharp);
  // In log space (the coefficients span decades); linearly where one is 0
  // (a log that says its turns are exact).
  if (n.turn_sharp <= 0 || n.turn_straight <= 0) return (1 - u) * n.turn_sharp + u * n.turn_straight;
  return std::exp((1 - u) * std::log(n.turn_sharp) + u * std::log(n.turn_straight));
}

double odometry_heading_variance(const HeadingNoise& n, double distance, double dtheta) {
  const double s = std::abs(distance), turn = std::abs(dtheta);
  const double radius = turn > 1e-12 ? s / turn : 1e12;
  return n.odometry_per_m * s + turn_coefficient(n, radius) * turn;
}

FusedHeading fuse_heading(double dtheta_odometry, double var_odometry, double dtheta_inertial,
                          double var_inertial) {
  FusedHeading f;
  const double total = var_odometry + var_inertial;
  f.odometry_weight = total > 0 ? var_inertial / total : 0.5;
  const double w = f.odometry_weight;
  f.dtheta = w * dtheta_odometry + (1 - w) * dtheta_inertial;
  f.variance = w * w * var_odometry + (1 - w) * (1 - w) * var_inertial;
  return f;
}

}  // namespace wallslam::filters
