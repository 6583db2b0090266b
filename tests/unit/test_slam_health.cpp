#include <gtest/gtest.h>

#include "slam_health.hpp"

namespace wallslam::filters {
namespace {

ScanOutcome scan(int k, bool localised, bool relocalising) {
  ScanOutcome s;
  s.utime = 1'000'000 + 200'000LL * k;
  s.localised = localised;
  s.relocalising = relocalising;
  s.position_sigma = relocalising ? 1.5 : 0.2;
  return s;
}

TEST(SlamHealth, SaysEachDivergenceAndEachGiveUpOnce) {
  SlamHealth health;
  WallSlamStats stats;
  const WallSlamOptions options;
  health.after_scan(scan(0, true, false), 1.0);
  EXPECT_TRUE(health.guard_faults(scan(0, true, false), stats, options).empty());
  stats.divergences = 1;
  const auto faults = health.guard_faults(scan(1, false, true), stats, options);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].first, "diverged");
  EXPECT_NE(faults[0].second.find("in 10 scans in a row"), std::string::npos) << faults[0].second;
  EXPECT_TRUE(health.guard_faults(scan(2, false, true), stats, options).empty());  // said once
  stats.relocalise_given_up = 1;
  stats.divergences = 2;
  const auto both = health.guard_faults(scan(3, false, true), stats, options);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1].first, "relocalise_gave_up");
  EXPECT_NE(both[1].second.find("for 30 s"), std::string::npos) << both[1].second;
}

TEST(SlamHealth, SaysOnceWhenThePoseFirstBecomesTooUncertain) {
  SlamHealth health;
  EXPECT_FALSE(health.after_scan(scan(0, true, false), 1.0));
  const auto first = health.after_scan(scan(1, false, true), 1.0);
  ASSERT_TRUE(first);
  EXPECT_NE(first->find("lost track at 0.2 s (scan 2)"), std::string::npos) << *first;
  EXPECT_NE(first->find("position sigma 1.50 m"), std::string::npos) << *first;
  EXPECT_FALSE(health.after_scan(scan(2, false, true), 1.0));  // the same stretch
  EXPECT_FALSE(health.after_scan(scan(3, true, false), 1.0));
  EXPECT_FALSE(health.after_scan(scan(4, false, true), 1.0));  // a second stretch: counted, not said
  EXPECT_EQ(health.relocalising_episodes(), 2);
  EXPECT_EQ(health.relocalising_scans(), 3);
  EXPECT_EQ(health.localised_scans(), 2);
}

TEST(SlamHealth, ARunWhoseMeasurementsHardlyEverUpdatedThePoseFails) {
  SlamHealth health;
  WallSlamStats stats;
  for (int k = 0; k < 100; ++k) health.after_scan(scan(k, k < 4, k >= 10), 1.0);
  const std::string why = health.failure(stats, 1);
  EXPECT_NE(why.find("4 of 100 scans"), std::string::npos) << why;
  EXPECT_NE(why.find("the trajectory is dead reckoning"), std::string::npos) << why;
  EXPECT_NE(why.find("variances may be larger"), std::string::npos) << why;  // uncertain in most scans

  SlamHealth enough;
  for (int k = 0; k < 100; ++k) enough.after_scan(scan(k, k < 10, false), 1.0);
  EXPECT_EQ(enough.failure(stats, 1), "");

  SlamHealth short_run;
  for (int k = 0; k < 49; ++k) short_run.after_scan(scan(k, false, false), 1.0);
  EXPECT_EQ(short_run.failure(stats, 0), "");  // too short to judge

  SlamHealthOptions off;
  off.min_localised_share = 0;
  SlamHealth never(off);
  for (int k = 0; k < 100; ++k) never.after_scan(scan(k, false, false), 1.0);
  EXPECT_EQ(never.failure(stats, 0), "");
}

TEST(SlamHealth, InnovationsThatDoNotFitTheNoiseSettingsAreAFault) {
  const SlamHealth health;
  WallSlamStats stats;
  stats.wall_updates = 49;
  stats.wall_nis_sum = 0.1 * 49;
  EXPECT_EQ(health.nis_fault(stats), "");  // too few to say
  stats.wall_updates = 100;
  stats.wall_nis_sum = 30;
  EXPECT_NE(health.nis_fault(stats).find("mean NIS of 100 wall updates 0.30"), std::string::npos);
  EXPECT_NE(health.nis_fault(stats).find("set larger than this log's"), std::string::npos);
  stats.wall_nis_sum = 200;
  EXPECT_EQ(health.nis_fault(stats), "");
  stats.wall_nis_sum = 1000;
  EXPECT_NE(health.nis_fault(stats).find("set smaller than this log's"), std::string::npos);
}

}  // namespace
}  // namespace wallslam::filters
