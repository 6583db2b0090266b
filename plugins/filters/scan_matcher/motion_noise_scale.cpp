#include "motion_noise_scale.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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
    samples_[axis].push_back({innovation2, sigma2, v});
    if (static_cast<int>(samples_[axis].size()) > options_.window) samples_[axis].pop_front();
    learn(axis);
  }
}

// A mean of squared innovations is carried by its largest few, and a
// match that failed (a door taken for a wall, a corridor's length) is one
// of them: on MRPT's SENA loop the largest sixth of them raised the
// distance scale to 3 where the odometry's distance fits its profile. The
// largest fifth are left out, and the mean of the rest is held to what a
// chi-square of one degree of freedom gives without its largest fifth.
double MotionNoiseScale::robust_estimate(int axis) const {
  const auto& window = samples_[axis];
  std::vector<double> ratios(window.size());
  const std::size_t kept = std::max<std::size_t>(1, window.size() - window.size() / 5);
  auto trimmed_mean_at = [&](double scale) {
    for (std::size_t i = 0; i < window.size(); ++i)
      ratios[i] = window[i].innovation2 / (scale * window[i].variance + window[i].measured);
    std::nth_element(ratios.begin(), ratios.begin() + static_cast<std::ptrdiff_t>(kept - 1), ratios.end());
    double sum = 0;
    for (std::size_t i = 0; i < kept; ++i) sum += ratios[i];
    return sum / static_cast<double>(kept);
  };
  // E[x | x below its 80th percentile] for x chi-square with one degree of
  // freedom: P(chi2_3 < 1.6424) / 0.8.
  constexpr double kTrimmedMean = 0.4372;
  // The trimmed mean falls as the scale grows: bisect in log scale over a
  // range wider than the one the scale is clamped to.
  double lo = std::log(1e-3), hi = std::log(1e3);
  if (trimmed_mean_at(std::exp(lo)) <= kTrimmedMean) return std::exp(lo);
  if (trimmed_mean_at(std::exp(hi)) >= kTrimmedMean) return std::exp(hi);
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (trimmed_mean_at(std::exp(mid)) > kTrimmedMean ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

void MotionNoiseScale::learn(int axis) {
  const auto& window = samples_[axis];
  if (static_cast<int>(window.size()) < options_.min_samples) return;
  // The profile moves only as far as the window surely shows: to the
  // nearer end of the estimate's two-sigma interval, so that the spread of
  // a few matches does not reweigh every motion. (Over n chi-square
  // samples of one degree of freedom that trimmed mean has a relative
  // sigma of about 1.73 / sqrt(n), by simulation; the full mean's is
  // sqrt(2 / n).)
  const double estimate = robust_estimate(axis);
  const double margin = 2 * 1.73 * estimate * std::sqrt(1.0 / static_cast<double>(window.size()));
  double scale = 1;
  if (estimate - margin > 1) scale = estimate - margin;
  else if (estimate + margin < 1) scale = estimate + margin;
  scale_[axis] = std::clamp(scale, options_.min_scale, options_.max_scale);
}

}  // namespace wallslam::filters
