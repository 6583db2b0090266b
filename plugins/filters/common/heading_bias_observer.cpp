#include "heading_bias_observer.hpp"

namespace wallslam::filters {

double HeadingBiasObserver::corrected_turn(double dtheta, double dt, double odometry_weight) const {
  if (!enabled() || dt <= 0) return dtheta;
  return dtheta - (1 - odometry_weight) * bias_ * dt;
}

void HeadingBiasObserver::observe(double correction, double dt, double odometry_weight) {
  if (!enabled() || dt <= 0) return;
  const double c = o_.max_rate * dt;
  bias_ -= (1 - odometry_weight) * std::clamp(correction, -c, c) / o_.time_constant;
  bias_ = std::clamp(bias_, -o_.max_rate, o_.max_rate);
}

}  // namespace wallslam::filters
