#pragma once
// How far a log's dead-reckoning variances are from what its odometry
// really does, learned from the scan matches. A dead-reckoning profile
// fits some logs and not others: the noise of a motion between two scans
// depends on how many odometry readings it was made of (a log with one
// pose per scan metres apart carries several times the variance per scan
// of one with readings at 10 Hz), which no fixed profile knows. Each match
// that fixes an axis measures the motion there; the spread of the
// dead-reckoned motion about those measurements, against the variance the
// profile gave it, is the scale the profile is off by on this log.

#include <Eigen/Core>
#include <array>
#include <deque>

namespace wallslam::filters {

struct MotionNoiseScaleOptions {
  int window = 50;          // matches the scales are learned over
  int min_samples = 10;     // matches on an axis before its scale moves from 1
  double min_scale = 1;     // the profile is a floor (see the README)
  double max_scale = 25;    // a profile is at most 25x too confident
  // A match counts on an axis only where it fixed that axis: its posterior
  // variance at most this share of the prior's (along a corridor the
  // match fixes no distance, and says nothing of the odometry's noise).
  double max_posterior_share = 0.7;
};

class MotionNoiseScale {
 public:
  explicit MotionNoiseScale(MotionNoiseScaleOptions options = {}) : options_(options) {}

  // The dead reckoning's covariance scaled by what has been learned: each
  // axis's standard deviation by the square root of its scale.
  Eigen::Matrix3d scaled(const Eigen::Matrix3d& dead_reckoning_cov) const;

  // One match: the dead reckoning's own covariance (unscaled), the prior
  // the match was given (scaled), the match's result and covariance.
  void add(const Eigen::Matrix3d& dead_reckoning_cov, const Eigen::Vector3d& prior,
           const Eigen::Matrix3d& prior_cov, const Eigen::Vector3d& posterior, const Eigen::Matrix3d& posterior_cov);

  // Variance scale of axis 0 (forward), 1 (sideways) or 2 (turn).
  double scale(int axis) const { return scale_[axis]; }

 private:
  struct Sample {
    double innovation2;  // the dead reckoning's squared innovation
    double measured;     // the match's own variance (sigma2) on the axis
    double variance;     // the dead reckoning's (unscaled) variance
  };
  // The scale s at which the window's innovation2 / (s variance +
  // measured), without its largest fifth, average what a chi-square of one
  // degree of freedom would.
  double robust_estimate(int axis) const;
  void learn(int axis);

  MotionNoiseScaleOptions options_;
  std::array<std::deque<Sample>, 3> samples_;
  std::array<double, 3> scale_{1, 1, 1};
};

}  // namespace wallslam::filters
