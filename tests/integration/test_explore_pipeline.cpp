// Exploration in closed loop on the lab site: each strategy, chosen by
// configuration, drives without collisions, writes explore_metrics.json
// and explore.png, and comes home; equal runs give equal bytes; the full
// state-machine run goes round the building.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

nlohmann::json explore(const TempDir& dir, const std::string& name, const std::string& explorer, int max_time,
                       int seed = 2) {
  const auto r = run_cli({"run", (share_dir() / "pipelines/explore_lab.yaml").string(), "--var",
                          "EXPLORER=" + explorer, "--var", "MAX_TIME=" + std::to_string(max_time), "--var",
                          "SEED=" + std::to_string(seed), "--out", (dir / name).string(), "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / name / "explore.png"));
  return nlohmann::json::parse(read_file(dir / name / "explore_metrics.json"));
}

}  // namespace

TEST(ExplorePipeline, EveryStrategyDrivesSafelyAndComesHome) {
  TempDir dir("explore_lab_short");
  for (const std::string explorer : {"state_machine", "graph", "frontier"}) {
    SCOPED_TRACE(explorer);
    const auto m = explore(dir, explorer, explorer, 240);
    for (const char* key : {"coverage_frac", "path_length_m", "duration_s", "collisions", "stuck_s", "home_distance_m"})
      EXPECT_TRUE(m.contains(key)) << key;
    // With the truth wired, the coverage in the frame of the path alignment
    // too: the lab's map keeps its frame, so it measures what the map as it
    // is does, within a few walls' worth.
    ASSERT_TRUE(m["coverage_frac_trajectory_aligned"].is_number());
    EXPECT_NEAR(m["coverage_frac_trajectory_aligned"].get<double>(), m["coverage_frac"].get<double>(), 0.15);
    EXPECT_EQ(m["strategy"], explorer);
    EXPECT_EQ(m["collisions"].get<int>(), 0);
    EXPECT_GT(m["path_length_m"].get<double>(), 60.0);
    EXPECT_GT(m["coverage_frac"].get<double>(), 0.1);
    EXPECT_LT(m["home_distance_m"].get<double>(), 3.0);
    EXPECT_NE(m["status"], "stuck");
    EXPECT_NE(m["status"], "lost");
  }
}

TEST(ExplorePipeline, EqualRunsGiveEqualBytes) {
  TempDir dir("explore_lab_determinism");
  explore(dir, "a", "graph", 150);
  explore(dir, "b", "graph", 150);
  for (const char* f : {"explore_metrics.json", "slam.tum", "map.json", "explore.png"})
    EXPECT_EQ(read_file(dir / "a" / f), read_file(dir / "b" / f)) << f;
}

TEST(ExplorePipeline, TheStateMachineGoesRoundTheBuilding) {
  TempDir dir("explore_lab_full");
  const auto m = explore(dir, "full", "state_machine", 1500, 1);
  EXPECT_GE(m["coverage_frac"].get<double>(), 0.85);
  EXPECT_EQ(m["collisions"].get<int>(), 0);
  EXPECT_LT(m["home_distance_m"].get<double>(), 3.0);
}

TEST(ExplorePipeline, ABadRegionIsRefused) {
  TempDir dir("explore_bad_region");
  const auto r = run_cli({"run", (share_dir() / "pipelines/explore_lab.yaml").string(), "--var", "REGION=10, 0, -10, 5",
                          "--out", (dir / "x").string(), "-q"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("region"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}
