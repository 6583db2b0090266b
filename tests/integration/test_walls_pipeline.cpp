// hough_walls and wall_endpoints in a pipeline: real data, and bad scans.

#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "wallslam/mrpt/rawlog.hpp"

using namespace wallslam;
using namespace wallslam::test;

namespace {

const char* kPipeline = R"(nodes:
  - { name: source, plugin: rawlog_player, params: { file: "${RAWLOG}" }, publishes: { scan: SCAN, odometry: ODOM } }
  - { name: dr, plugin: odometry_inertial, subscribes: { odometry: ODOM, scan: SCAN }, publishes: { motion: MOTION } }
  - { name: walls, plugin: hough_walls, subscribes: { scan: SCAN, motion: MOTION }, publishes: { walls: LINES } }
  - { name: ends, plugin: wall_endpoints, subscribes: { scan: SCAN, walls_in: LINES }, publishes: { walls: WALLS } }
  - { name: snapshots, plugin: wall_snapshots, params: { every: 30 }, subscribes: { scan: SCAN, walls: WALLS } }
)";

nlohmann::json run(const TempDir& dir, const std::string& rawlog) {
  write_file(dir / "p.yaml", kPipeline);
  const auto r = run_cli({"run", (dir / "p.yaml").string(), "--var", "RAWLOG=" + rawlog, "--out",
                          (dir / "out").string(), "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(read_file(dir / "out/metrics.json"));
}

core::msgs::laser_scan_t scan(int64_t utime, int beams, float range) {
  core::msgs::laser_scan_t s{};
  s.utime = utime;
  s.angle_min = static_cast<float>(-M_PI / 2);
  s.angle_increment = beams > 1 ? static_cast<float>(M_PI / (beams - 1)) : 0.0f;
  s.range_max = 40;
  s.ranges.assign(static_cast<std::size_t>(beams), range);
  s.nranges = beams;
  return s;
}

}  // namespace

TEST(WallsPipeline, FindsWallsInTheRealSenaRawlog) {
  if (sena_rawlog().empty()) GTEST_SKIP() << "mrpt-common datasets not installed";
  TempDir dir("walls_sena");
  const auto m = run(dir, sena_rawlog().string());
  EXPECT_EQ(m["nodes"]["walls"]["counters"]["scans"].get<int>(), 225);
  EXPECT_GT(m["nodes"]["walls"]["counters"]["walls"].get<int>(), 300);
  EXPECT_GT(m["nodes"]["ends"]["counters"]["free_ends"].get<int>() + m["nodes"]["ends"]["counters"]["corners"].get<int>(), 20);
  EXPECT_GT(read_file(dir / "out/wall_snapshots.png").size(), 10000u);
}

TEST(WallsPipeline, BadScansGiveNoWallsAndCountedWarnings) {
  TempDir dir("walls_bad");
  {
    mrpt_io::RawlogWriter w(dir / "bad.rawlog");
    int64_t t = 1577836800000000;
    for (int k = 0; k < 40; ++k, t += 200000) {
      core::msgs::odometry_t odo{};
      odo.utime = t;
      odo.x = 0.1 * k;
      w.write(odo);
      core::msgs::laser_scan_t s;
      if (k < 10) s = scan(t, 181, 5.0f);                  // fine
      else if (k < 15) s = scan(t, 181, NAN);              // all invalid
      else if (k < 20) s = scan(t, 181, INFINITY);         // all inf
      else if (k < 25) s = scan(t, 0, 0);                  // zero beams
      else s = scan(t, 361, 5.0f);                         // beam count changes
      w.write(s);
    }
  }
  const auto m = run(dir, (dir / "bad.rawlog").string());
  const auto& faults = m["nodes"]["walls"]["faults"];
  EXPECT_EQ(faults["empty_scan"].get<int>(), 10);
  EXPECT_GE(faults["zero_beams"].get<int>(), 1);
  EXPECT_EQ(faults["beam_count_changed"].get<int>(), 1);
  EXPECT_EQ(m["nodes"]["walls"]["counters"]["scans"].get<int>(), 40);
}
