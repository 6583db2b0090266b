// The SLAM pipeline end to end on the small simulated yard: it maps the
// walls and tracks the robot far better than dead reckoning, the compressed
// filter gives the EKF's trajectory, and equal runs give equal bytes.

#include <gtest/gtest.h>

#include <algorithm>

#include <mrpt/opengl/COpenGLScene.h>
#include <nlohmann/json.hpp>
#include <octomap/OcTree.h>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

struct SlamRun {
  nlohmann::json metrics;
  std::filesystem::path dir;
};

SlamRun run_slam(const TempDir& dir, const std::string& name, const std::vector<std::string>& sets = {}) {
  std::vector<std::string> args = {"run", (share_dir() / "pipelines/slam_sim.yaml").string(),
                                   "--var", "WORLD=../worlds/test_yard.yaml",
                                   "--var", "ROUTE=../worlds/test_yard_route.yaml",
                                   "--var", "SEED=4",
                                   "--out", (dir / name).string(), "-q"};
  add_sets(args, sets);
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return {nlohmann::json::parse(read_file(dir / name / "metrics.json")), dir / name};
}

nlohmann::json eval(const std::filesystem::path& est, const std::filesystem::path& gt, const std::string& align) {
  const auto r = run_cli({"eval", "--est", est.string(), "--gt", gt.string(), "--align", align});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST(SlamPipeline, MapsTheYardAndBeatsDeadReckoning) {
  TempDir dir("slam_yard");
  const SlamRun run = run_slam(dir, "cekf");
  const auto slam = run.metrics["nodes"]["slam"]["counters"];
  EXPECT_GE(slam["walls"].get<int>(), 8);   // the shed (4) and the L-shaped workshop (6), most of them
  EXPECT_GT(slam["wall_updates"].get<int>(), 1000);
  EXPECT_GT(slam["endpoint_updates"].get<int>(), 100);
  EXPECT_EQ(slam["failed_updates"].get<int>(), 0);
  const double slam_ate = eval(run.dir / "slam.tum", run.dir / "ground_truth.tum", "none")["ate_rmse_m"];
  const double dr_ate = eval(run.dir / "dead_reckoning.tum", run.dir / "ground_truth.tum", "first")["ate_rmse_m"];
  EXPECT_LT(slam_ate, 0.25);
  EXPECT_LT(slam_ate, 0.5 * dr_ate);
  // The map file is complete and readable.
  const auto map = nlohmann::json::parse(read_file(run.dir / "map.json"));
  EXPECT_EQ(map["format"], "wallslam-map");
  EXPECT_TRUE(map["complete"].get<bool>());
  EXPECT_EQ(map["walls"].size(), slam["walls"].get<std::size_t>());
  EXPECT_TRUE(std::filesystem::exists(run.dir / "map.png"));
  EXPECT_TRUE(std::filesystem::exists(run.dir / "map.svg"));
}

TEST(SlamPipeline, CompressedFilterGivesTheEkfTrajectory) {
  TempDir dir("slam_ekf_cekf");
  // A small visible map, compressed from the start, so that the chain of
  // local maps is used.
  const SlamRun c = run_slam(dir, "cekf", {"slam.params.visible_map_max_walls=3", "slam.params.plain_map_max_walls=0"});
  const SlamRun e = run_slam(dir, "ekf", {"slam.plugin=ekf"});
  EXPECT_GE(c.metrics["nodes"]["slam"]["counters"]["max_chain_depth"].get<int>(), 3);
  EXPECT_GT(c.metrics["nodes"]["slam"]["counters"]["moved_up"].get<int>(), 10);
  // Same poses to the last printed digit (1e-6 m, 1e-9 in the quaternion).
  EXPECT_EQ(read_file(c.dir / "slam.tum"), read_file(e.dir / "slam.tum"));
}

TEST(SlamPipeline, EqualRunsGiveEqualBytes) {
  TempDir dir("slam_determinism");
  const SlamRun a = run_slam(dir, "a");
  const SlamRun b = run_slam(dir, "b");
  for (const char* f : {"slam.tum", "map.json", "map.svg", "slam_cov.csv", "ground_truth.tum", "octomap.bt"})
    EXPECT_EQ(read_file(a.dir / f), read_file(b.dir / f)) << f;
}

TEST(SlamPipeline, ASinkOnAThreadOfItsOwnWritesTheSameBytes) {
  TempDir dir("slam_sink_thread");
  const SlamRun threaded = run_slam(dir, "threaded");  // the pipeline's octomap has `thread: true`
  const SlamRun inline_run = run_slam(dir, "inline", {"octomap.thread=false"});
  for (const char* f : {"octomap.bt", "octomap_height.png", "slam.tum", "map.json"})
    EXPECT_EQ(read_file(threaded.dir / f), read_file(inline_run.dir / f)) << f;
  EXPECT_EQ(threaded.metrics["nodes"]["octomap"]["counters"], inline_run.metrics["nodes"]["octomap"]["counters"]);
}

TEST(SlamPipeline, WritesAScene3DAndAnOctomapThatTheirToolsRead) {
  TempDir dir("slam_scene_octomap");
  const SlamRun run = run_slam(dir, "run");
  // The scene MRPT's SceneViewer3D opens: walls, path, true path, points.
  mrpt::opengl::COpenGLScene scene;
  ASSERT_TRUE(scene.loadFromFile((run.dir / "map.3Dscene").string()));
  std::size_t objects = 0;
  for (auto it = scene.getViewport()->begin(); it != scene.getViewport()->end(); ++it) ++objects;
  EXPECT_EQ(objects, 4u);
  // The 3-D occupancy tree: the tilted scans of the yard's buildings and
  // ground, at the OctoMap resolution asked for.
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary((run.dir / "octomap.bt").string()));
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.2);
  std::size_t occupied = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) occupied += tree.isNodeOccupied(*it);
  EXPECT_GT(occupied, 500u);
  EXPECT_GT(run.metrics["nodes"]["octomap"]["counters"]["scans_inserted"].get<int>(), 50);
  EXPECT_TRUE(std::filesystem::exists(run.dir / "octomap_height.png"));
}

// MRPT's ICP-SLAM beside the wall SLAM on the same drive (compare_sim.yaml):
// both trajectories and the ICP point map are written, the batch-ready map
// evaluation too, and on the yard's tilted ground the wall SLAM is the
// better of the two.
TEST(SlamPipeline, RunsMrptIcpSlamBesideTheWallSlam) {
  TempDir dir("slam_compare");
  const auto out = dir / "cmp";
  const auto r = run_cli({"run", (share_dir() / "pipelines/compare_sim.yaml").string(), "--var",
                          "WORLD=../worlds/test_yard.yaml", "--var", "ROUTE=../worlds/test_yard_route.yaml", "--var",
                          "SEED=4", "--out", out.string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto metrics = nlohmann::json::parse(read_file(out / "metrics.json"));
  const auto icp = metrics["nodes"]["icp_slam"]["counters"];
  EXPECT_EQ(icp["scans"].get<int>(), metrics["nodes"]["slam"]["counters"]["scans"].get<int>());
  EXPECT_GT(icp["map_points"].get<int>(), 1000);
  const double wall_ate = eval(out / "slam.tum", out / "ground_truth.tum", "se2")["ate_rmse_m"];
  const double icp_ate = eval(out / "icp_slam.tum", out / "ground_truth.tum", "se2")["ate_rmse_m"];
  EXPECT_LT(wall_ate, 0.25);
  EXPECT_LT(wall_ate, icp_ate);
  const auto map_eval = nlohmann::json::parse(read_file(out / "map_eval.json"));
  EXPECT_GT(map_eval["map_coverage_trajectory_aligned_frac"].get<double>(), 0.8);
}

TEST(SlamPipeline, AMissingIcpConfigFileIsRefusedWithItsName) {
  TempDir dir("slam_compare_bad");
  const auto r = run_cli({"run", (share_dir() / "pipelines/compare_sim.yaml").string(), "--var",
                          "WORLD=../worlds/test_yard.yaml", "--var", "ROUTE=../worlds/test_yard_route.yaml", "--var",
                          "ICP_INI=" + (dir / "nope.ini").string(), "--out", (dir / "x").string(), "-q"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("nope.ini"), std::string::npos) << r.err;
}

namespace {

// The mock town route in the background, sent `signals` (kill arguments,
// e.g. "-INT") one after another, the first once its progress (plain lines
// off a terminal, one per 10% of the route) has reached `percent` (not after
// a time: a loaded machine gets there later, and the verdict must not change).
CommandResult interrupted_run(const TempDir& dir, const std::vector<std::string>& signals, int percent) {
  const std::string progress = (dir / "progress.txt").string();
  std::string cmd = "'" + cli().string() + "' run '" + (share_dir() / "pipelines/slam_sim.yaml").string() +
                    "' --out '" + (dir / "run").string() + "' 2> '" + progress + "' & pid=$!; " +
                    "for i in $(seq 1 6000); do grep -q 'wallslam: " + std::to_string(percent) + "%' '" + progress +
                    "' && break; kill -0 $pid 2>/dev/null || break; sleep 0.05; done";
  for (const auto& signal : signals) cmd += "; kill " + signal + " $pid";
  cmd += "; wait $pid";
  return run_shell(cmd);
}

}  // namespace

TEST(SlamPipeline, AnInterruptedRunWritesWhatItHas) {
  // Stopped part of the way along the route (a tenth of it), every sink
  // still writes its files, and metrics.json says the run was interrupted.
  TempDir dir("slam_interrupted");
  const auto r = interrupted_run(dir, {"-INT"}, 10);
  EXPECT_EQ(r.exit_code, 130) << r.err;
  const auto m = nlohmann::json::parse(read_file(dir / "run" / "metrics.json"));
  EXPECT_TRUE(m["interrupted"].get<bool>());
  EXPECT_LT(m["sim_duration_s"].get<double>(), 1300.0);
  EXPECT_GT(m["sim_duration_s"].get<double>(), 10.0);
  for (const char* f : {"slam.tum", "ground_truth.tum", "map.json", "map.png", "map.3Dscene", "octomap.bt"})
    EXPECT_GT(std::filesystem::file_size(dir / "run" / f), 0u) << f;
  EXPECT_NO_THROW(nlohmann::json::parse(read_file(dir / "run" / "map.json")));
}

TEST(SlamPipeline, ARunThatLosesEveryScanFailsNamingTheLaser) {
  // Every scan dropped: before, exit 0 with empty outputs and only a
  // warning from the map writer.
  TempDir dir("slam_no_laser");
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_sim.yaml").string(), "--var",
                          "WORLD=../worlds/test_yard.yaml", "--var", "ROUTE=../worlds/test_yard_route.yaml", "--set",
                          "sim.laser_dropout=1", "-o", (dir / "run").string(), "-q"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("channel SCAN (from sim) carried nothing in "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("and walls, endpoints, octomap need it: that sensor is lost"), std::string::npos) << r.err;
  // One line: what came after the laser (motions, the map) is not listed.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(read_file(dir / "run" / "metrics.json").find("that sensor is lost"), std::string::npos);
}
