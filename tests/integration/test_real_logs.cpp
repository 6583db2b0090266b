// Real logs in: CARMEN logs imported and played, MRPT's own apps reading
// what we write, and runs whose output would be meaningless failing loudly.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "wallslam/mrpt/rawlog.hpp"

using namespace wallslam;
using namespace wallslam::test;
namespace fs = std::filesystem;

namespace {

const char* const kCarmenLogs[] = {"aces", "csail", "edmonton", "freiburg-101", "orebro"};

fs::path carmen_log(const std::string& name) { return datasets_dir() / "carmen" / (name + "-corrected.log.gz"); }

nlohmann::json read_json(const fs::path& file) { return nlohmann::json::parse(read_file(file)); }

int count_lines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

// Scans and odometry readings in a rawlog, read back by our MRPT adapter.
std::pair<int, int> rawlog_contents(const fs::path& file) {
  mrpt_io::RawlogReader reader(file);
  mrpt_io::RawlogObservation o;
  int scans = 0, odometry = 0;
  while (reader.next(o)) {
    scans += std::holds_alternative<core::msgs::laser_scan_t>(o.data);
    odometry += std::holds_alternative<core::msgs::odometry_t>(o.data);
  }
  return {scans, odometry};
}

// A robot driving along a wall 3 m to its left, 0.1 m per scan; scans
// [first_nan, first_nan + nan_scans) have no valid beam; every
// observation at one time when `one_time`.
void write_wall_drive(const fs::path& file, int scans, int first_nan, int nan_scans, bool one_time) {
  mrpt_io::RawlogWriter w(file);
  int64_t t = 1577836800000000;
  for (int k = 0; k < scans; ++k) {
    if (!one_time) t += 200000;
    core::msgs::odometry_t odo{};
    odo.utime = t;
    odo.x = 0.1 * k;
    w.write(odo);
    core::msgs::laser_scan_t s{};
    s.utime = t;
    s.angle_min = -1.5707963f;
    s.angle_increment = 0.0174533f;
    s.range_max = 30;
    s.sensor_pose[2] = 0.4;
    for (int i = 0; i < 181; ++i) {
      const double a = s.angle_min + i * s.angle_increment;
      const bool sees_wall = a > 0.35 && a < 2.8;
      s.ranges.push_back(sees_wall ? static_cast<float>(3.0 / std::sin(a)) : INFINITY);
    }
    if (k >= first_nan && k < first_nan + nan_scans) s.ranges.assign(181, NAN);
    s.nranges = 181;
    w.write(s);
  }
}

}  // namespace

TEST(RealLogs, EverySharedCarmenLogImportsWithItsRepairsReported) {
  if (!fs::exists(datasets_dir() / "carmen")) GTEST_SKIP() << "no shared datasets folder next to the project";
  TempDir dir("import_carmen");
  for (const std::string name : kCarmenLogs) {
    SCOPED_TRACE(name);
    const fs::path out = dir / (name + ".rawlog"), gt = dir / (name + ".gt.tum");
    const auto r = run_cli({"import-carmen", carmen_log(name).string(), "-o", out.string(), "--gt", gt.string(),
                            "--odometry-noise", "standard", "--seed", "3"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("times:"), std::string::npos) << r.err;  // the repair report, on stderr
    const auto report = read_json(dir / (name + ".import.json"));
    const int scans = report["repairs"]["counts"]["scans"].get<int>();
    EXPECT_GT(scans, 200);
    const auto [rawlog_scans, rawlog_odometry] = rawlog_contents(out);
    EXPECT_EQ(rawlog_scans, scans);
    EXPECT_GE(rawlog_odometry, scans);  // an odometry reading at every scan at least
    EXPECT_EQ(count_lines(gt), scans);  // corrected logs: a reference pose per scan
  }
}

TEST(RealLogs, TheSameSeedGivesTheSameBytesAndAnotherSeedOtherOdometry) {
  if (!fs::exists(carmen_log("orebro"))) GTEST_SKIP() << "no shared datasets folder next to the project";
  TempDir dir("import_seed");
  for (const std::string run : {"a", "b", "c"}) {
    const std::string seed = run == "c" ? "2" : "1";
    const auto r = run_cli({"import-carmen", carmen_log("orebro").string(), "-o", (dir / (run + ".rawlog")).string(),
                            "--odometry-noise", "standard", "--seed", seed});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(read_file(dir / "a.rawlog"), read_file(dir / "b.rawlog"));
  EXPECT_NE(read_file(dir / "a.rawlog"), read_file(dir / "c.rawlog"));
}

TEST(RealLogs, TheCarmenPlayerPlaysWhatImportWrites) {
  if (!fs::exists(carmen_log("orebro"))) GTEST_SKIP() << "no shared datasets folder next to the project";
  TempDir dir("carmen_player");
  ASSERT_EQ(run_cli({"import-carmen", carmen_log("orebro").string(), "-o", (dir / "o.rawlog").string(), "--gt",
                     (dir / "o.gt.tum").string()})
                .exit_code,
            0);
  // The player is under test, not the SLAM (which fails this log: see
  // AWallSlamThatOnlyDeadReckonsFailsAndSaysWhy).
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_carmen.yaml").string(), "--var",
                          "LOG=" + carmen_log("orebro").string(), "--set", "slam.params.min_localised_share=0",
                          "--out", (dir / "run").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The reference poses at the same repaired times, byte for byte.
  EXPECT_EQ(read_file(dir / "run/ground_truth.tum"), read_file(dir / "o.gt.tum"));
  EXPECT_EQ(count_lines(dir / "run/slam.tum"), 237);
}

TEST(RealLogs, MrptsIcpSlamAppPlaysAnImportedRawlog) {
  const fs::path ini = "/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini";
  if (!fs::exists(carmen_log("orebro"))) GTEST_SKIP() << "no shared datasets folder next to the project";
  if (!fs::exists(ini) || run_shell("command -v icp-slam").exit_code != 0) GTEST_SKIP() << "mrpt-apps not installed";
  TempDir dir("icp_app");
  ASSERT_EQ(run_cli({"import-carmen", carmen_log("orebro").string(), "-o", (dir / "o.rawlog").string(),
                     "--odometry-noise", "standard"})
                .exit_code,
            0);
  // The demo settings, reading our rawlog, without windows.
  const auto edit = run_shell("sed -e 's|^rawlog_file=.*|rawlog_file=" + (dir / "o.rawlog").string() +
                              "|; s|^SHOW_PROGRESS_3D_REAL_TIME=1|SHOW_PROGRESS_3D_REAL_TIME=0|; "
                              "s|^SAVE_3D_SCENE=1|SAVE_3D_SCENE=0|; s|^SAVE_POSE_LOG=0|SAVE_POSE_LOG=1|' '" +
                              ini.string() + "' > '" + (dir / "run.ini").string() + "'");
  ASSERT_EQ(edit.exit_code, 0) << edit.err;
  const auto r = run_shell("cd '" + dir.path().string() + "' && icp-slam run.ini");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(count_lines(dir / "LOG_ICP-SLAM/log_estimated_path.txt"), 230);
}

TEST(RealLogs, ALaserAtHeightZeroFailsTheRunAndSaysWhy) {
  if (!fs::exists(carmen_log("orebro"))) GTEST_SKIP() << "no shared datasets folder next to the project";
  TempDir dir("laser_height");
  ASSERT_EQ(run_cli({"import-carmen", carmen_log("orebro").string(), "-o", (dir / "z0.rawlog").string(),
                     "--laser-height", "0"})
                .exit_code,
            0);
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_rawlog.yaml").string(), "--var",
                          "RAWLOG=" + (dir / "z0.rawlog").string(), "--out", (dir / "run").string(), "-q"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("laser height 0.00 m: every line is taken for ground"), std::string::npos) << r.err;
  // What the run produced is still written, and says why it failed.
  EXPECT_GT(count_lines(dir / "run/slam.tum"), 200);
  const auto m = read_json(dir / "run/metrics.json");
  ASSERT_GE(m["failures"].size(), 1u);
  EXPECT_NE(m["failures"].dump().find("laser height 0.00 m"), std::string::npos) << m["failures"].dump();
}

TEST(RealLogs, AWallSlamThatOnlyDeadReckonsFailsAndSaysWhy) {
  // Orebro with its odometry as logged: the coarse odometry profile (a raw
  // wheeled base's variances) keeps the pose too uncertain to start a wall,
  // and the run must not pass for SLAM; the default profile maps it.
  if (!fs::exists(carmen_log("orebro"))) GTEST_SKIP() << "no shared datasets folder next to the project";
  TempDir dir("dead_reckoning_only");
  const auto run = [&](const std::string& profile, std::vector<std::string> extra) {
    std::vector<std::string> args{"run", (share_dir() / "pipelines/slam_carmen.yaml").string(), "--var",
                                  "LOG=" + carmen_log("orebro").string(), "--var", "ODOMETRY=" + profile, "--out",
                                  (dir / profile).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args);
  };
  // Walls confirmed over the hough_walls default of four scans, and the
  // scan matcher refusing matches of under 0.3 of the points (Orebro's
  // turns in place): with the pipeline's two scans, or the matcher's 0.2,
  // the coarse profile localises (116 of 237 scans).
  const auto coarse =
      run("coarse", {"--set", "walls.params.confirm_scans=4", "--set", "matcher.params.min_match_fraction=0.3"});
  EXPECT_EQ(coarse.exit_code, 1);
  EXPECT_NE(coarse.err.find("the trajectory is dead reckoning"), std::string::npos) << coarse.err;
  EXPECT_NE(coarse.err.find("variances may be larger than this log's odometry needs"), std::string::npos);
  EXPECT_NE(coarse.err.find("lost track at"), std::string::npos) << coarse.err;  // said when it began
  EXPECT_EQ(count_lines(dir / "coarse/slam.tum"), 237);                          // outputs still written
  const auto m = read_json(dir / "coarse/metrics.json");
  const auto& slam = m["nodes"]["slam"]["counters"];
  EXPECT_LT(slam["localised_scans"].get<int>(), 24);  // under one scan in ten of 237 (min_localised_share)
  EXPECT_GT(slam["relocalising_scans"].get<int>(), 118);
  EXPECT_EQ(m["nodes"]["slam"]["faults"]["lost_track"].get<int>(), 1);

  const auto fine = run("fine", {});
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  const auto f = read_json(dir / "fine/metrics.json");
  EXPECT_GT(f["nodes"]["slam"]["counters"]["localised_scans"].get<int>(), 60);
  EXPECT_GT(f["nodes"]["slam"]["counters"]["walls"].get<int>(), 2);
}

TEST(RealLogs, OnTheSenaLoopTheDefaultProfileLearnsTheTurnNoiseItLacks) {
  // MRPT's SENA log: the raw odometry of an uncalibrated base, whose turns
  // are far noisier than the default (fine) profile says. The scan matcher
  // learns it (a turn variance about 9 times the profile's), and the run
  // keeps track; with the profile as given and the matcher's earlier gate
  // (16.3) it lost track (the `diverged` fault).
  if (sena_rawlog().empty()) GTEST_SKIP() << "mrpt-common datasets not installed";
  TempDir dir("sena_learned_noise");
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_rawlog.yaml").string(), "--var",
                          "RAWLOG=" + sena_rawlog().string(), "--out", (dir / "run").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_json(dir / "run/metrics.json");
  const auto& learned = m["nodes"]["matcher"]["values"];
  EXPECT_GT(learned["odometry_variance_scale_turn"].get<double>(), 4);
  EXPECT_LT(learned["odometry_variance_scale_forward"].get<double>(), 2);
  EXPECT_FALSE(m["nodes"]["slam"]["faults"].contains("diverged")) << m["nodes"]["slam"]["faults"].dump();
  EXPECT_FALSE(m["nodes"]["slam"]["faults"].contains("lost_track"));
  EXPECT_GT(m["nodes"]["slam"]["counters"]["localised_scans"].get<int>(), 112);  // of 225 scans
}

// ATE (se2 alignment) of a trajectory file against a reference.
double ate(const fs::path& est, const fs::path& gt) {
  const auto r = run_cli({"eval", "--est", est.string(), "--gt", gt.string(), "--align", "se2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["ate_rmse_m"].get<double>();
}

TEST(RealLogs, InACorridorBuildingTheScanMatchAndTheRightAnglesKeepTheHeading) {
  // ACES with the standard odometry noise: a building of corridors at right
  // angles, whose every turn costs the odometry heading.
  if (!fs::exists(carmen_log("aces"))) GTEST_SKIP() << "no shared datasets folder next to the project";
  TempDir dir("aces_heading");
  const auto run = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {"run", (share_dir() / "pipelines/slam_carmen.yaml").string(), "--var",
                                     "LOG=" + carmen_log("aces").string(), "--var", "NOISE=standard", "--var",
                                     "NOISE_SEED=2", "--out", (dir / out).string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  run("default", {});
  run("without", {"--set", "matcher.enabled=false", "--set", "slam.right_angle_tolerance_deg=0"});
  const double dead_reckoning = ate(dir / "default/odometry.tum", dir / "default/ground_truth.tum");
  const double with = ate(dir / "default/slam.tum", dir / "default/ground_truth.tum");
  const double without = ate(dir / "without/slam.tum", dir / "without/ground_truth.tum");
  EXPECT_LT(with, 0.5 * dead_reckoning);
  EXPECT_LT(with, 0.5 * without);
  const auto m = read_json(dir / "default/metrics.json");
  EXPECT_GT(m["nodes"]["matcher"]["counters"]["matched"].get<int>(), 300);  // of 440 scans
  EXPECT_GT(m["nodes"]["slam"]["counters"]["right_angle_updates"].get<int>(), 5);
  EXPECT_GT(m["nodes"]["slam"]["counters"]["right_angle_headings"].get<int>(), 20);
  EXPECT_EQ(read_json(dir / "without/metrics.json")["nodes"]["matcher"]["counters"]["matched"].get<int>(), 0);
}

TEST(RealLogs, ARunThatDropsMostOfItsInputFailsAndSaysWhy) {
  // Every observation at one timestamp, as MRPT's carmen2rawlog writes them.
  TempDir dir("dropped_input");
  write_wall_drive(dir / "one_time.rawlog", 60, 0, 0, /*one_time=*/true);
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_rawlog.yaml").string(), "--var",
                          "RAWLOG=" + (dir / "one_time.rawlog").string(), "--out", (dir / "run").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("dropped"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not newer than the last"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("wallslam: faults: "), std::string::npos) << r.err;  // the one-line summary
}

TEST(RealLogs, StrictMakesAnyFaultFatal) {
  TempDir dir("strict");
  // Five scans of sixty lost: faults the run survives.
  write_wall_drive(dir / "drive.rawlog", 60, 20, 5, /*one_time=*/false);
  const auto args = [&](const std::string& out) {
    return std::vector<std::string>{"run", (share_dir() / "pipelines/slam_rawlog.yaml").string(), "--var",
                                    "RAWLOG=" + (dir / "drive.rawlog").string(), "--out", (dir / out).string()};
  };
  const auto plain = run_cli(args("plain"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(plain.err.find("walls.empty_scan 5"), std::string::npos) << plain.err;
  auto strict_args = args("strict");
  strict_args.push_back("--strict");
  const auto strict = run_cli(strict_args);
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_NE(strict.err.find("--strict: faults: "), std::string::npos) << strict.err;
  EXPECT_EQ(read_file(dir / "plain/slam.tum"), read_file(dir / "strict/slam.tum"));  // outputs still written
}

TEST(RealLogs, EvalShiftsTheEstimatesClockByTheTimeOffset) {
  TempDir dir("time_offset");
  std::string gt, est;
  for (int k = 0; k < 50; ++k) {
    char line[160];
    std::snprintf(line, sizeof line, "%.6f %.3f 0 0 0 0 0 1\n", 100 + 0.2 * k, 0.1 * k);
    gt += line;
    std::snprintf(line, sizeof line, "%.6f %.3f 0 0 0 0 0 1\n", 120 + 0.2 * k, 0.1 * k);
    est += line;
  }
  write_file(dir / "gt.tum", gt);
  write_file(dir / "est.tum", est);
  const auto off = run_cli({"eval", "--est", (dir / "est.tum").string(), "--gt", (dir / "gt.tum").string()});
  EXPECT_EQ(off.exit_code, 1);  // twenty seconds apart: nothing matches
  const auto on = run_cli({"eval", "--est", (dir / "est.tum").string(), "--gt", (dir / "gt.tum").string(),
                           "--time-offset", "-20"});
  ASSERT_EQ(on.exit_code, 0) << on.err;
  const auto j = nlohmann::json::parse(on.out);
  EXPECT_EQ(j["poses_matched"].get<int>(), 50);
  EXPECT_LT(j["ate_rmse_m"].get<double>(), 1e-9);
}

TEST(RealLogs, DenseTrajectoriesHaveAPoseAtEveryOdometryReading) {
  if (!fs::exists(carmen_log("aces"))) GTEST_SKIP() << "no shared datasets folder next to the project";
  TempDir dir("dense");
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_carmen.yaml").string(), "--var",
                          "LOG=" + carmen_log("aces").string(), "--set", "trajectory.params.dense=true", "--set",
                          "slam.params.min_localised_share=0", "--out",
                          (dir / "run").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const int scans = 440, dense = count_lines(dir / "run/slam.tum"), odometry = count_lines(dir / "run/odometry.tum");
  EXPECT_GT(dense, 10 * scans);
  EXPECT_LE(dense, odometry);
  // In time order, each time once.
  std::ifstream in(dir / "run/slam.tum");
  double t, last = -1;
  std::string rest;
  while (in >> t && std::getline(in, rest)) {
    EXPECT_GT(t, last);
    last = t;
  }
}
