#include "inertial_integrator.hpp"

#include <cmath>

namespace wallslam::filters {

InertialIntegrator::InertialIntegrator(InertialOptions options) : options_(options) {}

double InertialIntegrator::vertical_rate(const Eigen::Vector3d& gyro, double pitch, double roll) {
  return (gyro.y() * std::sin(roll) + gyro.z() * std::cos(roll)) / std::cos(pitch);
}

void InertialIntegrator::add(int64_t utime, const Eigen::Vector3d& gyro, double pitch, double roll) {
  const double a = options_.lowpass_a;
  filtered_ = started_ ? Eigen::Vector3d(a * filtered_ + (1 - a) * gyro) : gyro;
  started_ = true;
  history_.push_back({utime, pitch, roll});
  const std::size_t depth = static_cast<std::size_t>(options_.delay_samples) + 1;
  if (history_.size() > depth) history_.pop_front();
  if (history_.size() < depth) return;  // not enough samples to look back yet
  // The filtered rate belongs `delay_samples` back, with that sample's attitude.
  const Raw& back = history_.front();
  const double rate = vertical_rate(filtered_, back.pitch, back.roll);
  if (processed_.empty()) {
    processed_.push_back({back.utime, 0.0, rate});
    return;
  }
  const HeadingSample& prev = processed_.back();
  const double dt = (back.utime - prev.utime) * 1e-6;
  processed_.push_back({back.utime, prev.heading + 0.5 * (prev.rate + rate) * dt, rate});
}

std::optional<double> InertialIntegrator::heading_at(int64_t utime) const {
  if (processed_.empty() || utime < processed_.front().utime || utime > processed_.back().utime)
    return std::nullopt;
  // Processed samples are few (pruned to about a second); a linear scan from
  // the back finds the bracket quickly, scans being recent.
  for (std::size_t i = processed_.size() - 1; i > 0; --i) {
    const HeadingSample& hi = processed_[i];
    const HeadingSample& lo = processed_[i - 1];
    if (utime >= lo.utime) {
      // Integrate the linearly varying rate up to utime (trapezoid, exact
      // for the model used between samples).
      const double dt = (utime - lo.utime) * 1e-6;
      const double span = (hi.utime - lo.utime) * 1e-6;
      const double rate_at = span > 0 ? lo.rate + (hi.rate - lo.rate) * dt / span : lo.rate;
      return lo.heading + 0.5 * (lo.rate + rate_at) * dt;
    }
  }
  return processed_.front().heading;
}

void InertialIntegrator::prune_before(int64_t utime) {
  while (processed_.size() > 2 && processed_[1].utime < utime) processed_.pop_front();
}

void InertialIntegrator::reset() {
  started_ = false;
  filtered_.setZero();
  history_.clear();
  processed_.clear();
}

}  // namespace wallslam::filters
