// A stage's timing summary: over a long input, the p99 of its first and of
// its last minute, so that a stage that slows down as the map grows shows.

#include <gtest/gtest.h>

#include "wallslam/metrics.hpp"

using namespace wallslam;

TEST(StageTiming, LongInputsGetTheirFirstAndLastMinuteP99) {
  core::NodeMetrics m("slam");
  // 600 calls over 600 s of input, each 1 ms more than the last.
  for (int i = 0; i < 600; ++i) m.add_stage_time(1e-3 * (i + 1));
  const auto j = m.timing_json(600);
  EXPECT_EQ(j["calls"].get<int>(), 600);
  // The first 60 calls take 1..60 ms, the last 60 541..600 ms.
  EXPECT_NEAR(j["p99_first_minute_us"].get<double>(), 60e3, 1);
  EXPECT_NEAR(j["p99_last_minute_us"].get<double>(), 600e3, 1);
  EXPECT_NEAR(j["max_us"].get<double>(), 600e3, 1);
  // Two minutes or less of input: no windows.
  EXPECT_FALSE(m.timing_json(120).contains("p99_first_minute_us"));
  EXPECT_FALSE(m.timing_json().contains("p99_last_minute_us"));
}
