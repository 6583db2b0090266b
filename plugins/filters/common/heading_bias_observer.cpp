#include "heading_bias_observer.hpp"

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

HeadingBiasObserver::HeadingBiasObserver(HeadingBiasOptions o)
    : o_(o), max_rate_(geometry::deg2rad(o.max_rate_deg_s)) {}

double HeadingBiasObserver::corrected_turn(double dtheta, double dt, double odometry_weight) const {
  if (!enabled() || dt <= 0) return dtheta;
  return dtheta - (1 - odometry_weight) * bias_ * dt;
}

void HeadingBiasObserver::observe(double correction, double dt, double odometry_weight) {
  if (!enabled() || dt <= 0) return;
  const double c = max_rate_ * dt;
  bias_ -= (1 - odometry_weight) * std::clamp(correction, -c, c) / o_.time_constant;
  bias_ = std::clamp(bias_, -max_rate_, max_rate_);
}

}  // namespace wallslam::filters
