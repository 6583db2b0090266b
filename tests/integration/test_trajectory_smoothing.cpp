// The filter's trajectory smoothed against the final map at the end of a
// run (`smooth`, on by default): every scan's pose goes to the trajectory
// file re-estimated, closer to the truth than the filter had it then, with
// the filter's own covariance.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

double ate(const std::filesystem::path& run) {
  const auto r = run_cli({"eval", "--est", (run / "slam.tum").string(), "--gt", (run / "ground_truth.tum").string(),
                          "--align", "se2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["ate_rmse_m"].get<double>();
}

// The covariance columns of slam_cov.csv (all but t, x, y, theta).
std::vector<std::string> covariances(const std::filesystem::path& file) {
  std::istringstream in(read_file(file));
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    std::size_t at = 0;
    for (int comma = 0; comma < 4 && at != std::string::npos; ++comma) at = line.find(',', at + 1);
    out.push_back(at == std::string::npos ? line : line.substr(at));
  }
  return out;
}

}  // namespace

TEST(TrajectorySmoothing, TheWrittenTrajectoryIsSmoothedAgainstTheFinalMap) {
  TempDir dir("trajectory_smoothing");
  const auto run = [&](const std::string& out, const std::string& smooth) {
    return run_cli({"run", (share_dir() / "pipelines/slam_sim.yaml").string(), "--var", "WORLD=../worlds/test_yard.yaml",
                    "--var", "ROUTE=../worlds/test_yard_route.yaml", "--set", "slam.smooth=" + smooth, "--out",
                    (dir / out).string(), "-q", "--no-timing"});
  };
  const auto on = run("on", "true");
  ASSERT_EQ(on.exit_code, 0) << on.err;
  const auto off = run("off", "false");
  ASSERT_EQ(off.exit_code, 0) << off.err;

  const auto m = nlohmann::json::parse(read_file(dir / "on" / "metrics.json"));
  const auto& slam = m["nodes"]["slam"]["counters"];
  const int scans = slam["scans"].get<int>();
  EXPECT_GT(scans, 100);
  EXPECT_EQ(slam["smoothed_scans"].get<int>(), scans);
  EXPECT_GT(slam["smoothing_measurements"].get<int>(), scans);
  EXPECT_EQ(m["nodes"]["trajectory"]["counters"]["corrections"].get<int>(), scans);
  EXPECT_FALSE(m["nodes"]["slam"]["faults"].contains("smoothing"));
  const auto m_off = nlohmann::json::parse(read_file(dir / "off" / "metrics.json"));
  EXPECT_FALSE(m_off["nodes"]["slam"]["counters"].contains("smoothed_scans"));

  // Closer to the truth (on this yard 2.5 -> 1.8 cm).
  EXPECT_LT(ate(dir / "on"), 0.85 * ate(dir / "off"));
  // The same poses, each with the filter's covariance of its time.
  EXPECT_NE(read_file(dir / "on" / "slam.tum"), read_file(dir / "off" / "slam.tum"));
  EXPECT_EQ(covariances(dir / "on" / "slam_cov.csv"), covariances(dir / "off" / "slam_cov.csv"));
}
