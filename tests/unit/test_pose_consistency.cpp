// The pose consistency check: errors drawn from the covariance give a mean
// NEES of about 3 (2 and 1 for position and heading), errors ten times as
// large about 300; a filter in a frame of its own is not compared at all.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "pose_consistency.hpp"

using wallslam::sinks::PoseConsistency;

namespace {

// True poses along a line, estimates off by errors of `scale` times the
// covariance's sigmas (x 0.2 m, y 0.1 m, heading 0.01 rad, x and y correlated).
PoseConsistency run(double scale, const Eigen::Vector3d& frame_offset = Eigen::Vector3d::Zero()) {
  Eigen::Matrix3d cov;
  cov << 0.04, 0.01, 0, 0.01, 0.01, 0, 0, 0, 1e-4;
  const Eigen::Matrix3d l = cov.llt().matrixL();
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  PoseConsistency c;
  for (int k = 0; k < 4000; ++k) {
    const int64_t t = 1'000'000 + 200'000LL * k;
    const Eigen::Vector3d truth(0.5 * k, 0, 0.1);
    c.add_truth(t, truth);
    c.add_truth(t + 50'000, truth);  // truths between the estimates are fine
    const Eigen::Vector3d e = k == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(scale * l * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    c.add_estimate(t, truth + e + frame_offset, cov);
  }
  c.add_estimate(999, Eigen::Vector3d::Zero(), cov);  // no true pose of its time: not compared
  return c;
}

}  // namespace

TEST(PoseConsistency, ErrorsTheCovarianceExplainsGiveANeesOfThree) {
  const auto r = run(1.0).report();
  EXPECT_EQ(r.poses, 4000);
  EXPECT_FALSE(r.frames_differ);
  EXPECT_NEAR(r.nees, 3.0, 0.15);
  EXPECT_NEAR(r.position_nees, 2.0, 0.12);
  EXPECT_NEAR(r.heading_nees, 1.0, 0.08);
  EXPECT_NEAR(r.within_95, 0.95, 0.015);
}

TEST(PoseConsistency, ErrorsTenTimesLargerShowAsOverconfidence) {
  const auto r = run(10.0).report();
  EXPECT_NEAR(r.nees, 300.0, 20.0);
  EXPECT_LT(r.within_95, 0.1);
}

TEST(PoseConsistency, AFilterInAFrameOfItsOwnIsNotCompared) {
  const auto r = run(1.0, Eigen::Vector3d(3, -2, 0)).report();
  EXPECT_TRUE(r.frames_differ);
  EXPECT_EQ(r.poses, 0);
}
