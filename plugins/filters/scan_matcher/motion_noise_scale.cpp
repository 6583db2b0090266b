#include "motion_noise_scale.hpp"

#include <algorithm>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

Eigen::Matrix3d MotionNoiseScale::scaled(const Eigen::Matrix3d& dead_reckoning_cov) const {
  const Eigen::Vector3d s(std::sqrt(scale_[0]), std::sqrt(scale_[1]), std::sqrt(scale_[2]));
  return s.asDiagonal() * dead_reckoning_cov * s.asDiagonal();
}

// On one axis the match is, in effect, the prior p combined with a scan
// measurement z of variance sigma2 = p q / (p - q) (q: the posterior's),
// and moved the prior by the gain K = (p - q) / p of the innovation
// z - prior. That innovation's square is expected to be the odometry's
// true variance plus sigma2, so (innovation^2 - sigma2) over the profile's
// variance, summed over the window, is the scale.
void MotionNoiseScale::add(const Eigen::Matrix3d& dead_reckoning_cov, const Eigen::Vector3d& prior,
                           const Eigen::Matrix3d& prior_cov, const Eigen::Vector3d& posterior,
                           const Eigen::Matrix3d& posterior_cov) {
  for (int axis = 0; axis < 3; ++axis) {
    const double p = prior_cov(axis, axis), q = posterior_cov(axis, axis), v = dead_reckoning_cov(axis, axis);
    if (!(p > 0) || !(v > 0) || !(q > 0) || q > options_.max_posterior_share * p) continue;
    const double moved = axis == 2 ? geometry::wrap_angle(posterior[2] - prior[2]) : posterior[axis] - prior[axis];
    const double gain = (p - q) / p;
    const double innovation2 = (moved / gain) * (moved / gain);
    const double sigma2 = p * q / (p - q);
    // A bad match counts as a large error, not as an unbounded one.
    const double bound = 16 * (scale_[axis] * v + sigma2);
    samples_[axis].push_back({std::min(innovation2, bound) - sigma2, v});
    if (static_cast<int>(samples_[axis].size()) > options_.window) samples_[axis].pop_front();
    learn(axis);
  }
}

void MotionNoiseScale::learn(int axis) {
  const auto& window = samples_[axis];
  if (static_cast<int>(window.size()) < options_.min_samples) return;
  double excess = 0, variance = 0;
  for (const Sample& s : window) {
    excess += s.excess;
    variance += s.variance;
  }
  // The profile moves only as far as the window surely shows: to the
  // nearer end of the estimate's two-sigma interval (a chi-square mean of
  // n samples has a relative sigma of sqrt(2 / n)), so that the spread of
  // a few matches does not reweigh every motion.
  const double estimate = excess / variance;
  const double margin = 2 * std::abs(estimate) * std::sqrt(2.0 / static_cast<double>(window.size()));
  double scale = 1;
  if (estimate - margin > 1) scale = estimate - margin;
  else if (estimate + margin < 1) scale = estimate + margin;
  scale_[axis] = std::clamp(scale, options_.min_scale, options_.max_scale);
}

}  // namespace wallslam::filters
