// The odometry_inertial plugin in a pipeline on simulated data: better than
// odometry alone, and degrading gracefully under sensor faults.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

std::string pipeline(const std::string& mode, const std::string& faults) {
  return R"(seed: 2
robot: $include{)" + (share_dir() / "robots/artv2.yaml").string() + R"(}
nodes:
  - name: sim
    plugin: simulator
    params:
      world: )" + (share_dir() / "worlds/test_yard.yaml").string() + R"(
      route: )" + (share_dir() / "worlds/test_yard_route.yaml").string() + R"(
)" + faults + R"(
    publishes: { scan: SCAN, odometry: ODOM, imu: IMU, ground_truth: GT }
  - name: dr
    plugin: odometry_inertial
    params: { mode: )" + mode + R"( }
    subscribes: { odometry: ODOM, imu: IMU, scan: SCAN }
    publishes: { motion: MOTION, pose: POSE }
  - name: out
    plugin: trajectory_writer
    subscribes: { pose: POSE, ground_truth: GT }
)";
}

nlohmann::json run(const TempDir& dir, const std::string& name, const std::string& mode,
                   const std::string& faults = "") {
  write_file(dir / (name + ".yaml"), pipeline(mode, faults));
  const auto r = run_cli({"run", (dir / (name + ".yaml")).string(), "--out", (dir / name).string(), "-q"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(read_file(dir / name / "metrics.json"));
}

double ate(const TempDir& dir, const std::string& name) {
  const auto r = run_cli({"eval", "--est", (dir / name / "trajectory.tum").string(), "--gt",
                          (dir / name / "ground_truth.tum").string(), "--align", "first"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["ate_rmse_m"].get<double>();
}

}  // namespace

TEST(DeadReckoning, FusedBeatsOdometryOnlyAndNeverExtrapolates) {
  TempDir dir("dr_modes");
  const auto fused = run(dir, "fused", "fused");
  run(dir, "odometry", "odometry_only");
  const auto counters = fused["nodes"]["dr"]["counters"];
  EXPECT_GT(counters["scans"].get<int>(), 600);
  EXPECT_EQ(counters["extrapolated"].get<int>(), 0);
  EXPECT_EQ(counters["imu_outage_scans"].get<int>(), 0);
  EXPECT_EQ(fused["faults_total"].get<int>(), 0);
  const double w = fused["nodes"]["dr"]["values"]["mean_odometry_weight"].get<double>();
  // Both sources count: the fibre-optic gyro carries most of the weight,
  // the odometry some of it on the straights.
  EXPECT_GT(w, 0.01);
  EXPECT_LT(w, 0.9);
  EXPECT_LT(ate(dir, "fused"), ate(dir, "odometry"));
}

TEST(DeadReckoning, ImuOutageFallsBackToOdometryAndIsCounted) {
  TempDir dir("dr_outage");
  const auto m = run(dir, "outage", "fused", "      imu_outages: [30, 45]");
  const auto dr = m["nodes"]["dr"];
  // 15 s at 5 Hz of scans without IMU.
  EXPECT_NEAR(dr["counters"]["imu_outage_scans"].get<int>(), 75, 5);
  EXPECT_EQ(dr["faults"]["imu_outage"].get<int>(), 1);
  EXPECT_EQ(dr["counters"]["extrapolated"].get<int>(), 0);
}

TEST(DeadReckoning, OutOfOrderSamplesAreDroppedAndCounted) {
  TempDir dir("dr_backwards");
  const auto m = run(dir, "backwards", "fused", "      stamp_backwards: 0.02\n      stamp_jitter: 0.002");
  const auto faults = m["nodes"]["dr"]["faults"];
  EXPECT_GT(faults["odometry_out_of_order"].get<int>(), 10);
  EXPECT_GT(faults["imu_out_of_order"].get<int>(), 10);
  // Still a usable trajectory.
  EXPECT_LT(ate(dir, "backwards"), 3.0);
}

TEST(DeadReckoning, LostScansAndNanBeamsDoNotDisturbIt) {
  TempDir dir("dr_scans");
  const auto m = run(dir, "scans", "fused", "      laser_dropout: 0.3\n      laser_nan: 0.1");
  EXPECT_EQ(m["nodes"]["dr"]["counters"]["extrapolated"].get<int>(), 0);
  EXPECT_LT(m["nodes"]["dr"]["counters"]["scans"].get<int>(), 600);
  EXPECT_LT(ate(dir, "scans"), 3.0);
}
