// `wallslam simulate`: byte-identical rawlogs per seed, readable by MRPT's
// own tools, with the ground truth and the world picture.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

CommandResult simulate(const TempDir& dir, const std::string& name, int seed, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"simulate", (share_dir() / "worlds/test_yard.yaml").string(), "--route",
                                   (share_dir() / "worlds/test_yard_route.yaml").string(), "-o",
                                   (dir / (name + ".rawlog")).string(), "--seed", std::to_string(seed), "-q"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args);
}

}  // namespace

TEST(Simulate, SameSeedGivesByteIdenticalRawlog) {
  TempDir dir("simulate_determinism");
  ASSERT_EQ(simulate(dir, "a", 3).exit_code, 0);
  ASSERT_EQ(simulate(dir, "b", 3).exit_code, 0);
  ASSERT_EQ(simulate(dir, "c", 4).exit_code, 0);
  const std::string a = read_file(dir / "a.rawlog");
  EXPECT_GT(a.size(), 1000000u);
  EXPECT_EQ(a, read_file(dir / "b.rawlog"));
  EXPECT_NE(a, read_file(dir / "c.rawlog"));
  EXPECT_EQ(read_file(dir / "a.gt.tum"), read_file(dir / "b.gt.tum"));
}

TEST(Simulate, RawlogEditSeesTheExpectedCountsPerLabel) {
  TempDir dir("simulate_mrpt");
  ASSERT_EQ(simulate(dir, "yard", 1, {"--duration", "20"}).exit_code, 0);
  const auto info = run_shell("rawlog-edit --info -i '" + (dir / "yard.rawlog").string() + "'");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  auto count = [&](const std::string& label) {
    const std::regex re(label + "\\s*/\\s*(\\d+)\\s*/");
    std::smatch m;
    return std::regex_search(info.out, m, re) ? std::stoi(m[1]) : -1;
  };
  // 20 s of scans at 5 Hz (t = 0 .. 20 s); the other sensors run on for the
  // 200 ms until the last scan is delivered: odometry at 20 Hz to 20.2 s,
  // IMU every 35 ms, sonar at 10 Hz.
  EXPECT_EQ(count("LASER"), 101) << info.out;
  EXPECT_EQ(count("ODOMETRY"), 405) << info.out;
  EXPECT_EQ(count("IMU"), 578) << info.out;
  EXPECT_EQ(count("SONAR"), 203) << info.out;
  EXPECT_NE(info.out.find("Observations format               : Yes"), std::string::npos);
}

TEST(Simulate, WritesGroundTruthPictureAndPipeline) {
  TempDir dir("simulate_outputs");
  ASSERT_EQ(simulate(dir, "yard", 1, {"--png", (dir / "yard.png").string(), "--duration", "5"}).exit_code, 0);
  EXPECT_GT(read_file(dir / "yard.png").size(), 10000u);
  const std::string gt = read_file(dir / "yard.gt.tum");
  EXPECT_EQ(std::count(gt.begin(), gt.end(), '\n'), 105);  // 20 Hz over 5.2 s
  // The saved pipeline repeats the run.
  const auto rerun = run_cli({"run", (dir / "yard.pipeline.yaml").string(), "--out", (dir / "again").string(), "-q"});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_EQ(read_file(dir / "yard.rawlog"), read_file(dir / "again/yard.rawlog"));
}

TEST(Simulate, BadWorldFileIsOneLine) {
  TempDir dir("simulate_bad");
  write_file(dir / "w.yaml", "name: w\nbounds: [-20, -20, 20, 20]\nstart: { x: 0, y: 0 }\nbuildings:\n"
                             "  - { name: home, rect: [-2, -2, 2, 2] }\n");
  write_file(dir / "r.yaml", "waypoints: [[5, 5], [10, 10]]\n");
  const auto r = run_cli({"simulate", (dir / "w.yaml").string(), "--route", (dir / "r.yaml").string(), "-o",
                          (dir / "x.rawlog").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("w.yaml:3:8: start: the robot starts inside (or against) building 'home'"), std::string::npos)
      << r.err;
}

TEST(Simulate, TheRawlogPipelinesScanMatchWaitsForATurnWithoutGyro) {
  // A simulated rawlog has an IMU: the scan matcher leaves the fused turns
  // alone; with the dead reckoning told to use odometry only it matches.
  TempDir dir("simulate_scan_matcher");
  ASSERT_EQ(simulate(dir, "yard", 1, {"--duration", "30"}).exit_code, 0);
  const auto run = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {"run", (share_dir() / "pipelines/slam_rawlog.yaml").string(), "--var",
                                     "RAWLOG=" + (dir / "yard.rawlog").string(), "--out", (dir / out).string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(read_file(dir / out / "metrics.json"))["nodes"]["matcher"]["counters"];
  };
  const auto fused = run("fused", {});
  EXPECT_EQ(fused["matched"].get<int>(), 0);
  EXPECT_EQ(fused["inertial_heading"].get<int>(), fused["motions"].get<int>() - 1);  // all but the first
  const auto odometry = run("odometry", {"--set", "dead_reckoning.mode=odometry_only"});
  EXPECT_EQ(odometry["inertial_heading"].get<int>(), 0);
  EXPECT_GT(odometry["matched"].get<int>(), 100);  // of 151 scans
}

TEST(Simulate, GeneratesACityAndItsRouteThatCanBeDriven) {
  TempDir dir("simulate_city");
  const auto made = run_cli({"simulate", "--generate-city", "300x250", "--buildings", "12", "--seed", "4", "-o",
                             (dir / "town.yaml").string(), "-q"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string world = read_file(dir / "town.yaml");
  EXPECT_NE(world.find("--generate-city 300x250 --buildings 12 --seed 4"), std::string::npos);
  EXPECT_EQ(std::count(world.begin(), world.end(), '\n') > 20, true);
  EXPECT_NE(read_file(dir / "town_route.yaml").find("world: town.yaml"), std::string::npos);
  // The same command again writes the same bytes.
  std::filesystem::create_directories(dir / "again");
  ASSERT_EQ(run_cli({"simulate", "--generate-city", "300x250", "--buildings", "12", "--seed", "4", "-o",
                     (dir / "again/town.yaml").string(), "-q"})
                .exit_code,
            0);
  EXPECT_EQ(read_file(dir / "again/town.yaml"), world);
  EXPECT_EQ(read_file(dir / "again/town_route.yaml"), read_file(dir / "town_route.yaml"));
  // A drive through it: wall SLAM maps what it passes.
  const auto run = run_cli({"run", (share_dir() / "pipelines/slam_sim.yaml").string(), "--var",
                            "WORLD=" + (dir / "town.yaml").string(), "--var", "ROUTE=" + (dir / "town_route.yaml").string(),
                            "--out", (dir / "run").string(), "--max-seconds", "240", "-q"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto eval = nlohmann::json::parse(read_file(dir / "run/map_eval.json"));
  EXPECT_GT(eval["map_walls_on_survey"].get<int>(), 5);
  EXPECT_GT(eval["map_coverage_in_range_frac"].get<double>(), 0.3);
}

TEST(Simulate, BadCityOptionsAreOneLineNamingTheOption) {
  TempDir dir("simulate_city_bad");
  const auto expect_error = [&](std::vector<std::string> args, const std::string& what) {
    args.insert(args.begin(), "simulate");
    args.insert(args.end(), {"-o", (dir / "c.yaml").string()});
    const auto r = run_cli(args);
    EXPECT_NE(r.exit_code, 0) << what;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  };
  expect_error({"--generate-city", "300by300"}, "--generate-city: expected WIDTHxHEIGHT in metres");
  expect_error({"--generate-city", "300x"}, "expected WIDTHxHEIGHT");
  expect_error({"--generate-city", "50x50"}, "100 m to 5000 m");
  expect_error({"--generate-city", "300x300", "--buildings", "500"}, "--buildings must be 1 to");
  expect_error({"--buildings", "5"}, "--buildings requires --generate-city");
  EXPECT_FALSE(std::filesystem::exists(dir / "c.yaml"));
}
