#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "turn_slip_calibration.hpp"

using wallslam::filters::TurnSlipCalibration;
using wallslam::filters::TurnSlipOptions;

namespace {

constexpr double kDt = 0.2;  // s per scan interval

// The odometry's turn for a true one: over-reported by (k |rate| + b |pitch|)
// times (1 + noise n), n one draw per turn.
double odometry_turn(double dtheta, double pitch, double k, double b, double relative) {
  return dtheta * (1 + (k * std::abs(dtheta) / kDt + b * std::abs(pitch)) * (1 + relative));
}

// Turns left and right at rates 0.2..0.8 rad/s, on inclines 0..0.2 rad, 10
// intervals each, with straights between.
template <class F>
void drive(int turns, unsigned seed, F&& interval) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> rate(0.2, 0.8), incline(0, 0.2);
  std::normal_distribution<double> noise(0, 1);
  for (int t = 0; t < turns; ++t) {
    const double r = rate(rng) * (t % 2 ? -1 : 1), p = incline(rng), n = noise(rng);
    for (int i = 0; i < 10; ++i) interval(r * kDt, p, n);
    for (int i = 0; i < 5; ++i) interval(0.0, p, 0.0);
  }
}

}  // namespace

TEST(TurnSlipCalibration, LearnsTheSlipFromTheGyroAndTakesItOut) {
  TurnSlipCalibration slip;
  EXPECT_FALSE(slip.ready());
  drive(20, 1, [&](double d, double p, double) { slip.add(odometry_turn(d, p, 0.3, 0.5, 0), d, kDt, p); });
  ASSERT_TRUE(slip.ready());
  // Without a random part the model is exact: the corrected turn is the true one.
  for (const double d : {0.04, -0.1, 0.16})
    for (const double p : {0.0, 0.15})
      EXPECT_NEAR(slip.corrected(odometry_turn(d, p, 0.3, 0.5, 0), kDt, p), d, 2e-3 * std::abs(d)) << d << " " << p;
  EXPECT_NEAR(slip.slip()(1), 0.3, 0.02);
  EXPECT_NEAR(slip.slip()(2), 0.5, 0.05);
  EXPECT_LT(slip.variance_per_rad(), 1e-5);
}

TEST(TurnSlipCalibration, MeasuresTheVarianceOfWholeTurnsNotOfIntervals) {
  // A random part of 30 % per turn: the turn's error is one draw, 10 intervals long.
  TurnSlipCalibration slip;
  drive(400, 2, [&](double d, double p, double n) { slip.add(odometry_turn(d, p, 0.3, 0.5, 0.3 * n), d, kDt, p); });
  // Per turn of Θ rad at rate ω on incline φ the error is Θ (k ω + b φ) 0.3 n;
  // for ω ~ 0.5 rad/s, φ ~ 0.1 rad and Θ ~ 1 rad: a variance of about
  // (0.2 * 0.3)^2 = 3.6e-3 per turn, per radian about the same.
  EXPECT_GT(slip.variance_per_rad(), 1.5e-3);
  EXPECT_LT(slip.variance_per_rad(), 8e-3);
  EXPECT_EQ(slip.turns(), 400);
}

TEST(TurnSlipCalibration, ARobotProfileMakesItReadyBeforeAnyTurn) {
  TurnSlipOptions options;
  options.prior_slip = {0, 0.3, 0.5};
  options.prior_information = 0.1;
  TurnSlipCalibration slip(options);
  ASSERT_TRUE(slip.ready());
  EXPECT_FALSE(slip.variance(0.1).has_value());  // not measured yet: the caller keeps its own
  EXPECT_NEAR(slip.corrected(odometry_turn(0.1, 0.1, 0.3, 0.5, 0), kDt, 0.1), 0.1, 2e-3);
}
