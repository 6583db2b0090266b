// The odometry_inertial plugin in a pipeline on simulated data: better than
// odometry alone, and degrading gracefully under sensor faults.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

std::string pipeline(const std::string& mode, const std::string& faults, const std::string& dr_params, int seed) {
  return "seed: " + std::to_string(seed) + R"(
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
    params: { mode: )" + mode + dr_params + R"( }
    subscribes: { odometry: ODOM, imu: IMU, scan: SCAN }
    publishes: { motion: MOTION, pose: POSE }
  - name: out
    plugin: trajectory_writer
    subscribes: { pose: POSE, ground_truth: GT }
)";
}

nlohmann::json run(const TempDir& dir, const std::string& name, const std::string& mode,
                   const std::string& faults = "", const std::string& dr_params = "", int seed = 2) {
  write_file(dir / (name + ".yaml"), pipeline(mode, faults, dr_params, seed));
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
  const auto m = run(dir, "backwards", "fused", "      stamp_backwards: 0.02\n      stamp_jitter: 0.002\n      restamp: off");
  const auto faults = m["nodes"]["dr"]["faults"];
  EXPECT_GT(faults["odometry_out_of_order"].get<int>(), 10);
  EXPECT_GT(faults["imu_out_of_order"].get<int>(), 10);
  EXPECT_GT(m["nodes"]["sim"]["faults"]["time_backwards"].get<int>(), 20);  // counted where they enter
  // Still a usable trajectory.
  EXPECT_LT(ate(dir, "backwards"), 3.0);
}

TEST(DeadReckoning, StampsJitteredOutOfOrderAreRestampedNotDropped) {
  TempDir dir("dr_jitter");
  run(dir, "clean", "fused");
  const auto m = run(dir, "jitter", "fused", "      stamp_jitter: 0.1");
  const auto off = run(dir, "jitter_off", "fused", "      stamp_jitter: 0.1\n      restamp: off");
  // Every stream's clock engaged, and said so once.
  EXPECT_EQ(m["nodes"]["sim"]["faults"]["stamp_jitter"].get<int>(), 3);
  EXPECT_GT(m["nodes"]["sim"]["faults"]["time_backwards"].get<int>(), 1000);
  EXPECT_NEAR(m["nodes"]["sim"]["values"]["restamp.imu.jitter_ms"].get<double>(), 100, 20);
  // Out-of-order readings reach the dead reckoning only before the clocks
  // engage; without them, a fifth of all readings are dropped.
  auto drops = [](const nlohmann::json& run) {
    int n = 0;
    for (const char* kind : {"odometry_out_of_order", "imu_out_of_order", "scan_out_of_order"})
      n += run["nodes"]["dr"]["faults"].value(kind, 0);
    return n;
  };
  EXPECT_LT(drops(m), 200);
  EXPECT_GT(drops(off), 3000);
  EXPECT_LT(ate(dir, "jitter"), 2 * ate(dir, "clean"));
  EXPECT_LT(ate(dir, "jitter"), ate(dir, "jitter_off"));
}

TEST(DeadReckoning, AnImuOutageIsBridgedWithTheTurnSlipTheGyroShowed) {
  // The outage comes after the yard's first turns: the fit has learned the
  // base's turn slip by then. Each turn's slip has a random part, so one
  // route can be unlucky: five seeds.
  TempDir dir("dr_slip");
  const std::string outage = "      imu_outages: [90, 145]";
  int better = 0;
  double sum_on = 0, sum_off = 0;
  for (int seed = 1; seed <= 5; ++seed) {
    const std::string on = "on" + std::to_string(seed), off = "off" + std::to_string(seed);
    const auto m = run(dir, on, "fused", outage, "", seed);
    run(dir, off, "fused", outage, ", turn_calibration: false", seed);
    const auto dr = m["nodes"]["dr"];
    EXPECT_GT(dr["counters"]["outage_scans_slip_corrected"].get<int>(), 250);  // 55 s at 5 Hz
    EXPECT_GE(dr["counters"]["turn_slip.turns"].get<int>(), 3);
    const double a_on = ate(dir, on), a_off = ate(dir, off);
    better += a_on < a_off;
    sum_on += a_on;
    sum_off += a_off;
  }
  EXPECT_GE(better, 4);
  EXPECT_LT(sum_on, 0.8 * sum_off);
}

TEST(DeadReckoning, LostScansAndNanBeamsDoNotDisturbIt) {
  TempDir dir("dr_scans");
  const auto m = run(dir, "scans", "fused", "      laser_dropout: 0.3\n      laser_nan: 0.1");
  EXPECT_EQ(m["nodes"]["dr"]["counters"]["extrapolated"].get<int>(), 0);
  EXPECT_LT(m["nodes"]["dr"]["counters"]["scans"].get<int>(), 600);
  EXPECT_LT(ate(dir, "scans"), 3.0);
}
