#include <gtest/gtest.h>

#include <cmath>

#include "encoder_glitch_filter.hpp"

using wallslam::filters::EncoderGlitchFilter;
using wallslam::geometry::Pose2;

namespace {

constexpr int64_t kStep = 50000;  // 20 Hz

// Along x at `speed`; reading `jump_at` (if any) and all after it shifted by `jump`.
Pose2 reading(int i, double speed, int jump_at = -1, double jump = 0) {
  return {speed * i * kStep * 1e-6 + (jump_at >= 0 && i >= jump_at ? jump : 0), 0, 0};
}

}  // namespace

TEST(EncoderGlitchFilter, AJumpIsTakenOutOfThatReadingAndEveryLaterOne) {
  EncoderGlitchFilter filter({1.0, 2.0});
  for (int i = 0; i < 100; ++i) {
    bool jumped = false;
    const Pose2 p = filter.correct(i * kStep, reading(i, 0.5, 40, 0.3), 0.5, jumped);
    EXPECT_EQ(jumped, i == 40) << i;
    EXPECT_NEAR(p.x, reading(i, 0.5).x, 1e-9) << i;  // at constant speed the step before is exact
  }
  EXPECT_EQ(filter.jumps(), 1);
  EXPECT_NEAR(filter.removed_m(), 0.3, 1e-9);
}

TEST(EncoderGlitchFilter, FullSpeedIrregularStepsAndGapsAreNotJumps) {
  EncoderGlitchFilter filter({1.0, 2.0});
  int64_t t = 0;
  double x = 0;
  for (int i = 0; i < 200; ++i) {
    const int64_t dt = (i % 7 == 0) ? 300000 : (i % 50 == 0 ? 900000 : kStep);
    t += dt;
    x += 1.0 * dt * 1e-6;  // at max_speed all the way
    bool jumped = false;
    const Pose2 p = filter.correct(t, {x, 0.1 * x, 0}, 0, jumped);
    EXPECT_FALSE(jumped) << i;
    EXPECT_DOUBLE_EQ(p.x, x);
  }
  EXPECT_EQ(filter.jumps(), 0);
}

TEST(EncoderGlitchFilter, AReportedSpeedAboveTheProfileIsBelieved) {
  // A base faster than its profile says (3 m/s against 1 m/s) moves 15 cm a reading.
  EncoderGlitchFilter filter({1.0, 2.0});
  for (int i = 0; i < 50; ++i) {
    bool jumped = false;
    filter.correct(i * kStep, reading(i, 3.0), 3.0, jumped);
    EXPECT_FALSE(jumped) << i;
  }
}

TEST(EncoderGlitchFilter, FactorZeroTurnsItOff) {
  EncoderGlitchFilter filter({1.0, 0.0});
  bool jumped = false;
  filter.correct(0, {0, 0, 0}, 0, jumped);
  const Pose2 p = filter.correct(kStep, {5, 0, 0}, 0, jumped);
  EXPECT_FALSE(jumped);
  EXPECT_EQ(p.x, 5);
}
