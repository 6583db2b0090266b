// Motions that overtake their walls: a dead reckoning that waited for
// odometry across a gap sends the motions of several scans at once, before
// the walls of the first have come. The filter holds the later motions
// until each scan's walls have met the state of their own time; before, it
// dropped those walls (on MRPT's simulated graph-SLAM demo log, 500 of its
// 1,733 scans).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace wallslam::test;

TEST(OdometryBursts, EveryScansWallsReachTheFilterWhenMotionsComeInBursts) {
  const auto rawlog = mrpt_datasets_dir() / "graphslam-engine-demos/action_observations_map/simul.rawlog";
  if (!std::filesystem::exists(rawlog)) GTEST_SKIP() << "mrpt-common not installed";
  TempDir dir("odometry_bursts");
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_rawlog.yaml").string(), "--var",
                          "RAWLOG=" + rawlog.string(), "--out", dir.path().string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = nlohmann::json::parse(read_file(dir / "metrics.json"));
  const auto& nodes = m["nodes"];
  // The log does make the dead reckoning wait (and then catch up).
  EXPECT_GT(nodes["dead_reckoning"]["counters"]["odometry_gap_scans"].get<int>(), 50);
  const auto& slam = nodes["slam"];
  EXPECT_FALSE(slam["faults"].contains("walls_unmatched")) << slam["faults"].dump();
  EXPECT_FALSE(slam["counters"].contains("scans_without_walls")) << slam["counters"].dump();
  EXPECT_EQ(slam["received"]["walls"], slam["counters"]["scans"]);
}
