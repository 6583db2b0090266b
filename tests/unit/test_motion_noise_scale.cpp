// The dead reckoning's variance scale learned from scan matches: a profile
// too confident for the log is raised to about the odometry's true spread,
// a profile that fits stays as it is, and an axis the matches do not fix
// (a corridor's length) learns nothing.

#include <gtest/gtest.h>

#include "motion_noise_scale.hpp"
#include "wallslam/random.hpp"

namespace wallslam::filters {
namespace {

// `n` matches of motions whose odometry errs with `true_scale` times the
// profile's variance `profile` on each axis, each matched by a scan of
// variance `scan_variance` on the axes in `fixed` (elsewhere the match
// keeps the prior), combined with the prior as the matcher does; every
// `failed_every`-th match (0: none) is a failed one, as sure of itself as
// the others and 20 of its sigmas off. Returns the estimator.
MotionNoiseScale learn(double true_scale, int n, const Eigen::Vector3d& profile, const Eigen::Vector3d& scan_variance,
                       const Eigen::Vector3i& fixed, uint64_t seed, int failed_every = 0) {
  MotionNoiseScale scale;
  core::Rng rng(seed);
  const Eigen::Matrix3d dead_reckoning = profile.asDiagonal();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d truth(1.0, 0.0, 0.3);
    const Eigen::Matrix3d prior_cov = scale.scaled(dead_reckoning);
    Eigen::Vector3d prior, posterior, posterior_var;
    for (int a = 0; a < 3; ++a) {
      prior[a] = truth[a] + std::sqrt(true_scale * profile[a]) * rng.normal();
      const double p = prior_cov(a, a);
      if (!fixed[a]) {
        posterior[a] = prior[a];
        posterior_var[a] = p;
        continue;
      }
      const bool failed = failed_every > 0 && i % failed_every == 0;
      const double z = truth[a] + std::sqrt(scan_variance[a]) * (failed ? 20.0 : rng.normal());
      const double gain = p / (p + scan_variance[a]);
      posterior[a] = prior[a] + gain * (z - prior[a]);
      posterior_var[a] = p * scan_variance[a] / (p + scan_variance[a]);
    }
    scale.add(dead_reckoning, prior, prior_cov, posterior, posterior_var.asDiagonal());
  }
  return scale;
}

const Eigen::Vector3d kProfile(2e-4, 1e-4, 2e-4);
const Eigen::Vector3d kScan(5e-5, 5e-5, 3e-5);

TEST(MotionNoiseScale, AProfileTooConfidentIsRaisedToAboutTheOdometrysSpread) {
  const MotionNoiseScale s = learn(6.0, 400, kProfile, kScan, {1, 1, 1}, 1);
  for (int axis = 0; axis < 3; ++axis) {
    // The lower end of a two-sigma interval over 50 matches: below the
    // truth, well above the profile.
    EXPECT_GT(s.scale(axis), 3.0) << axis;
    EXPECT_LT(s.scale(axis), 6.5) << axis;
  }
}

TEST(MotionNoiseScale, AProfileThatFitsStaysAsItIs) {
  int raised = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const MotionNoiseScale s = learn(1.0, 300, kProfile, kScan, {1, 1, 1}, seed);
    for (int axis = 0; axis < 3; ++axis) raised += s.scale(axis) > 1.0;
  }
  EXPECT_LE(raised, 3);  // of 60 axes, a two-sigma bound may be crossed a few times
}

TEST(MotionNoiseScale, AProfileTooCautiousIsKeptByDefault) {
  const MotionNoiseScale s = learn(0.1, 300, kProfile, kScan, {1, 1, 1}, 3);
  for (int axis = 0; axis < 3; ++axis) EXPECT_EQ(s.scale(axis), 1.0) << axis;
}

TEST(MotionNoiseScale, AnAxisTheMatchesDoNotFixLearnsNothing) {
  // Along a corridor: the matches fix the sideways offset and the turn.
  const MotionNoiseScale s = learn(6.0, 300, kProfile, kScan, {0, 1, 1}, 4);
  EXPECT_EQ(s.scale(0), 1.0);
  EXPECT_GT(s.scale(1), 3.0);
  EXPECT_GT(s.scale(2), 3.0);
}

TEST(MotionNoiseScale, AFewFailedMatchesDoNotRaiseAProfileThatFits) {
  // One match in eight fails: a mean of the squared innovations would take
  // the scale to about 1 + 400 / 8 = 50 times the scan's share.
  int raised = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const MotionNoiseScale s = learn(1.0, 300, kProfile, kScan, {1, 1, 1}, seed, 8);
    for (int axis = 0; axis < 3; ++axis) raised += s.scale(axis) > 1.5;
  }
  EXPECT_LE(raised, 2);  // of 30 axes
  // And they do not hide a profile that is too confident.
  const MotionNoiseScale t = learn(6.0, 400, kProfile, kScan, {1, 1, 1}, 1, 8);
  for (int axis = 0; axis < 3; ++axis) EXPECT_GT(t.scale(axis), 3.0) << axis;
}

TEST(MotionNoiseScale, TheScaledCovarianceKeepsItsCorrelations) {
  MotionNoiseScale s;
  s = learn(9.0, 400, kProfile, kScan, {1, 1, 1}, 5);
  Eigen::Matrix3d c;
  c << 4, 1, 0.5, 1, 2, 0.2, 0.5, 0.2, 1;
  const Eigen::Matrix3d scaled = s.scaled(c);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(scaled(i, j), c(i, j) * std::sqrt(s.scale(i) * s.scale(j)), 1e-12) << i << j;
}

}  // namespace
}  // namespace wallslam::filters
