// The dead-reckoning parts: low-pass and delay, the rotation into the true
// vertical, the variance models and their fusion, the arc motion.

#include <gtest/gtest.h>

#include <cmath>

#include "heading_fusion.hpp"
#include "inertial_integrator.hpp"
#include "motion_model.hpp"
#include "odometry_buffer.hpp"
#include "wallslam/geometry/tilt.hpp"
#include "wallslam/random.hpp"

using namespace wallslam;
using namespace wallslam::filters;

namespace {
constexpr int64_t kPeriod = 35000;  // us
}

TEST(LowPass, StepReachesNinetyPercentAfterAboutThreeAndAHalfSamples) {
  InertialIntegrator integ({0.6, 0});
  integ.add(0, {0, 0, 0}, 0, 0);
  std::vector<double> response;
  for (int k = 0; k < 8; ++k) {
    integ.add((k + 1) * kPeriod, {0, 0, 1.0}, 0, 0);
    response.push_back(integ.filtered_rate().z());
  }
  // y_k = 1 - a^(k+1)
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(response[k], 1 - std::pow(0.6, k + 1), 1e-12) << k;
  // 90 % is crossed between k = 3 (0.870) and k = 4 (0.922): at about 3.5.
  EXPECT_LT(response[3], 0.9);
  EXPECT_GE(response[4], 0.9);
}

TEST(LowPass, DelayOfTwoSamplesAlignsTheIntegratedHeading) {
  // A constant turn starting at t = 1 s: the integrated heading should lag
  // the truth by no more than a fraction of a sample once compensated.
  const double rate = 0.5;
  auto heading_error = [&](int delay) {
    InertialIntegrator integ({0.6, delay});
    for (int k = 0; k <= 200; ++k) {
      const int64_t t = k * kPeriod;
      integ.add(t, {0, 0, t >= 1000000 ? rate : 0.0}, 0, 0);
    }
    const int64_t t = 150 * kPeriod;
    const double truth = rate * (t - 1000000) * 1e-6;
    return *integ.heading_at(t) - truth;
  };
  const double uncompensated = heading_error(0), compensated = heading_error(2);
  EXPECT_LT(uncompensated, -rate * 1.2 * kPeriod * 1e-6);  // about 1.5 samples late
  EXPECT_LT(std::abs(compensated), rate * 0.6 * kPeriod * 1e-6);
  EXPECT_LT(std::abs(compensated), std::abs(uncompensated) / 2);
}

TEST(VerticalRate, RotatesIntoTheTrueVerticalNotTheBodyAxis) {
  // A base on a slope (pitch 20 deg, roll -10 deg) turning about the world
  // vertical at 0.4 rad/s: body rates are R^T (0, 0, 0.4) with R the tilt.
  const double pitch = 0.35, roll = -0.17, yaw_rate = 0.4;
  const Eigen::Matrix3d tilt = geometry::rotation_zyx(0, pitch, roll);
  // d/dt Rz(psi) T: body rate = T^T (0, 0, psi_dot).
  const Eigen::Vector3d body = tilt.transpose() * Eigen::Vector3d(0, 0, yaw_rate);
  EXPECT_NEAR(InertialIntegrator::vertical_rate(body, pitch, roll), yaw_rate, 1e-12);
  EXPECT_GT(std::abs(body.z() - yaw_rate), 0.02);  // the body z rate alone is off
}

TEST(HeadingFusion, WeightGoesToOdometryStraightAndToInertialWhenTurning) {
  // A gyro noisier than the simulated one, so that straight driving trusts
  // the odometry.
  HeadingNoise n;
  n.inertial_c0 = 1.0e-7;
  n.inertial_c1 = 1.0e-5;
  const double dt = 0.2;
  const double straight = odometry_heading_variance(n, 0.16, 0.0005);
  const FusedHeading s = fuse_heading(0.0005, straight, 0.0, inertial_variance(n, dt));
  EXPECT_GT(s.odometry_weight, 0.7);
  const double turning = odometry_heading_variance(n, 0.01, 0.12);  // in place
  const FusedHeading t = fuse_heading(0.14, turning, 0.12, inertial_variance(n, dt));
  EXPECT_LT(t.odometry_weight, 0.01);
  EXPECT_NEAR(t.dtheta, 0.12, 0.001);
  // Turning radius decides: gentle curves trust odometry more than sharp ones.
  EXPECT_GT(turn_coefficient(n, 0.1), turn_coefficient(n, 2.0));
  EXPECT_GT(turn_coefficient(n, 2.0), turn_coefficient(n, 50.0));
  EXPECT_DOUBLE_EQ(turn_coefficient(n, 0.1), n.turn_sharp);
}

TEST(HeadingFusion, FusedVarianceMatchesMonteCarlo) {
  core::Rng rng(9);
  for (auto [ao, ai] : {std::pair{1e-6, 4e-6}, std::pair{3e-4, 2e-6}, std::pair{5e-6, 5e-6}}) {
    const int n = 200000;
    double sum = 0, sum2 = 0;
    const FusedHeading model = fuse_heading(0, ao, 0, ai);
    for (int i = 0; i < n; ++i) {
      const FusedHeading f = fuse_heading(rng.normal(0, std::sqrt(ao)), ao, rng.normal(0, std::sqrt(ai)), ai);
      sum += f.dtheta;
      sum2 += f.dtheta * f.dtheta;
    }
    const double var = sum2 / n - (sum / n) * (sum / n);
    EXPECT_NEAR(var / model.variance, 1.0, 0.02) << ao << " " << ai;
    EXPECT_NEAR(model.variance, ao * ai / (ao + ai), 1e-18);
  }
}

TEST(HeadingFusion, PaperEquationThirteenIsPosteriorPlusIncrement) {
  // w^2 (post + A_o) + (1-w)^2 (post + A_i) + 2 w (1-w) post
  const double post = 3e-4, ao = 2e-6, ai = 5e-6;
  const FusedHeading f = fuse_heading(0, ao, 0, ai);
  const double w = f.odometry_weight;
  const double eq13 = w * w * (post + ao) + (1 - w) * (1 - w) * (post + ai) + 2 * w * (1 - w) * post;
  EXPECT_NEAR(eq13, post + f.variance, 1e-15);
}

TEST(ArcMotion, EndPointAndCovarianceJacobian) {
  const ArcMotion straight = arc_motion(1.0, 0.0, 0.01, 0.0, 0.0);
  EXPECT_NEAR(straight.dx, 1.0, 1e-12);
  EXPECT_NEAR(straight.dy, 0.0, 1e-12);
  EXPECT_NEAR(straight.covariance(0, 0), 0.01, 1e-12);
  // A quarter circle of radius 2.
  const ArcMotion quarter = arc_motion(M_PI, M_PI / 2, 0, 0, 0);
  EXPECT_NEAR(quarter.dx, 2.0, 1e-12);
  EXPECT_NEAR(quarter.dy, 2.0, 1e-12);
  // Covariance against a numeric Jacobian.
  const double s = 0.7, th = 0.3, vs = 1e-3, vt = 2e-4;
  const ArcMotion m = arc_motion(s, th, vs, vt, 0);
  const double h = 1e-6;
  const ArcMotion ds = arc_motion(s + h, th, 0, 0, 0), dt = arc_motion(s, th + h, 0, 0, 0);
  Eigen::Matrix<double, 3, 2> j;
  j << (ds.dx - m.dx) / h, (dt.dx - m.dx) / h, (ds.dy - m.dy) / h, (dt.dy - m.dy) / h, 0, 1;
  const Eigen::Matrix3d numeric = j * Eigen::Vector2d(vs, vt).asDiagonal() * j.transpose();
  EXPECT_LT((numeric - m.covariance).norm(), 1e-8);
  // Near zero turn the series and the closed form agree.
  const ArcMotion a = arc_motion(1, 0.99e-4, 0, 0, 0), b = arc_motion(1, 1.01e-4, 0, 0, 0);
  EXPECT_NEAR(a.dy, b.dy, 2e-6);
}

TEST(OdometryBuffer, InterpolatesDropsOldAndMeasuresGaps) {
  OdometryBuffer b;
  EXPECT_TRUE(b.add(0, {0, 0, 0}));
  EXPECT_TRUE(b.add(100000, {1, 0, 0.2}));
  EXPECT_FALSE(b.add(100000, {9, 9, 9}));  // duplicate
  EXPECT_FALSE(b.add(50000, {9, 9, 9}));   // out of order
  EXPECT_TRUE(b.add(600000, {2, 0, 0.2}));
  const auto mid = b.at(50000);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->pose.x, 0.5, 1e-12);
  EXPECT_NEAR(mid->pose.theta, 0.1, 1e-12);
  EXPECT_NEAR(mid->path, 0.5, 1e-12);
  EXPECT_FALSE(b.at(700000));
  EXPECT_NEAR(b.largest_gap(0, 600000), 0.5, 1e-12);
  // A gap belongs to the interval it lies in: the one that starts at 0.1 s
  // is not the gap of the interval that ends there.
  EXPECT_NEAR(b.largest_gap(0, 100000), 0.1, 1e-12);
  EXPECT_NEAR(b.largest_gap(100000, 600000), 0.5, 1e-12);
}

TEST(OdometryBuffer, SquaredStepsCountEachReadingOnceAndCutStepsByTheirShare) {
  // One reading per 0.2 s scan, 1 m and 0.4 rad each.
  OdometryBuffer sparse;
  for (int i = 0; i <= 3; ++i) EXPECT_TRUE(sparse.add(200000 * i, {1.0 * i, 0, 0.4 * i}));
  const auto whole = sparse.squared_steps(200000, 400000);
  EXPECT_NEAR(whole.distance2, 1.0, 1e-12);
  EXPECT_NEAR(whole.turn2, 0.16, 1e-12);
  // Two steps: the sum of their squares, not the square of their sum.
  EXPECT_NEAR(sparse.squared_steps(0, 400000).distance2, 2.0, 1e-12);
  // Half of a step inside: a quarter of its square.
  const auto half = sparse.squared_steps(100000, 200000);
  EXPECT_NEAR(half.distance2, 0.25, 1e-12);
  EXPECT_NEAR(half.turn2, 0.04, 1e-12);
  // The same motion in ten readings per scan: a tenth of the sum.
  OdometryBuffer dense;
  for (int i = 0; i <= 30; ++i) EXPECT_TRUE(dense.add(20000 * i, {0.1 * i, 0, 0.04 * i}));
  EXPECT_NEAR(dense.squared_steps(200000, 400000).distance2, 0.1, 1e-12);
  EXPECT_NEAR(dense.squared_steps(200000, 400000).turn2, 0.016, 1e-12);
  // Outside the readings there is nothing.
  EXPECT_EQ(dense.squared_steps(700000, 900000).distance2, 0.0);
}

TEST(OdometryBuffer, AScanInsideAGapKnowsTheMotionItsPoseIsInterpolatedFrom) {
  OdometryBuffer b;
  EXPECT_TRUE(b.add(0, {0, 0, 0}));
  EXPECT_TRUE(b.add(100000, {0.1, 0, 0}));
  EXPECT_TRUE(b.add(600000, {1.1, 0, 0.4}));  // half a second without readings
  EXPECT_TRUE(b.add(700000, {1.2, 0, 0.4}));
  const auto g = b.inside_gap(225000, 0.3);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->fraction, 0.25, 1e-12);
  EXPECT_NEAR(g->distance, 1.0, 1e-12);  // all of the gap's motion is in the reading after it
  EXPECT_NEAR(g->turn, 0.4, 1e-12);
  EXPECT_FALSE(b.inside_gap(600000, 0.3));  // at a reading: nothing interpolated
  EXPECT_FALSE(b.inside_gap(50000, 0.3));   // between readings closer than the gap threshold
  EXPECT_FALSE(b.inside_gap(225000, 0.6));  // a gap shorter than the threshold is none
  EXPECT_FALSE(b.inside_gap(800000, 0.3));  // past the readings
}

TEST(ArcMotion, WhatTheOdometryReportsBeyondAnArcIsKept) {
  // Encoders along an arc: nothing beyond it.
  const ArcMotion arc = arc_motion(1.0, 0.3, 0, 0, 0);
  const Eigen::Vector2d none = off_arc_offset({arc.dx, arc.dy, arc.dtheta}, 1.0);
  EXPECT_NEAR(none.norm(), 0, 1e-12);
  // A sideways step of 0.2 m (a re-anchored odometry): kept whole.
  const Eigen::Vector2d side = off_arc_offset({0.0, 0.2, 0.0}, 0.0);
  EXPECT_NEAR(side.x(), 0, 1e-12);
  EXPECT_NEAR(side.y(), 0.2, 1e-12);
}
