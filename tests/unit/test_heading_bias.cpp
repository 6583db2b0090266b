// The heading-rate bias observer: it learns a constant bias from the
// corrections a filter makes, whatever that filter's gain, and one large
// correction (a loop closure) moves it little.

#include <gtest/gtest.h>

#include "heading_bias_observer.hpp"
#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

// The clamp: 0.02 deg/s (3.5e-4 rad/s), the pipelines' default.
constexpr double kMaxRateDegS = 0.02;
namespace {

// A heading that drifts by the uncorrected bias each scan, pulled back by
// a fraction `gain` of its error by the map; returns the observer after
// `seconds`.
HeadingBiasObserver run(double bias, double gain, double seconds, double odometry_weight = 0) {
  HeadingBiasObserver obs({150.0, kMaxRateDegS});
  const double dt = 0.2;
  double error = 0;  // heading estimate minus truth
  for (double t = 0; t < seconds; t += dt) {
    const double turn_error = (1 - odometry_weight) * bias * dt;  // what the motion's turn carries
    error += obs.corrected_turn(turn_error, dt, odometry_weight);
    const double correction = -gain * error;
    error += correction;
    obs.observe(correction, dt, odometry_weight);
  }
  return obs;
}

TEST(HeadingBias, LearnsAConstantBiasWhateverTheFiltersGain) {
  const double bias = 5e-5;  // rad/s: 10 deg/h
  for (double gain : {0.02, 0.2, 0.9}) {
    SCOPED_TRACE(gain);
    EXPECT_NEAR(run(bias, gain, 1500).bias(), bias, 0.05 * bias);
    EXPECT_NEAR(run(-bias, gain, 1500).bias(), -bias, 0.05 * bias);
  }
}

TEST(HeadingBias, OdometryTurnsTeachNothing) {
  EXPECT_DOUBLE_EQ(run(5e-5, 0.2, 600, /*odometry_weight=*/1).bias(), 0.0);
}

TEST(HeadingBias, OneLargeCorrectionMovesItLittle) {
  HeadingBiasObserver obs({150.0, kMaxRateDegS});
  obs.observe(0.02, 0.2, 0);  // a loop closure turning the heading back by a degree
  EXPECT_NEAR(std::abs(obs.bias()), geometry::deg2rad(kMaxRateDegS) * 0.2 / 150, 1e-15);
  EXPECT_DOUBLE_EQ(obs.corrected_turn(0.1, 0.2, 0), 0.1 - obs.bias() * 0.2);
}

TEST(HeadingBias, OffLeavesTheTurnAlone) {
  HeadingBiasObserver obs({0.0, kMaxRateDegS});
  obs.observe(0.01, 0.2, 0);
  EXPECT_DOUBLE_EQ(obs.bias(), 0.0);
  EXPECT_DOUBLE_EQ(obs.corrected_turn(0.1, 0.2, 0), 0.1);
}

}  // namespace
}  // namespace wallslam::filters
