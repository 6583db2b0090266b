// Bad features found and undone by replay, on the simulated site of the
// paper's failures (share/worlds/failure_cases.yaml): a bus parked in front
// of a building that drives off while the robot is round the block. On the
// second lap the building is seen through the bus's wall; the filter goes
// back to before the bus entered the map and replays without it.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

// The bus's side that faces the street: y = -1.35, x from 8 to 20.
constexpr double kBusY = -1.35, kBusX0 = 8, kBusX1 = 20;

bool on_bus_line(double x0, double y0, double x1, double y1) {
  const bool along = std::abs(y0 - y1) < 0.5 && std::abs(0.5 * (y0 + y1) - kBusY) < 0.5;
  return along && std::max(x0, x1) > kBusX0 + 1 && std::min(x0, x1) < kBusX1 - 1;
}

struct SiteRun {
  nlohmann::json metrics, map;
  std::filesystem::path dir;
};

SiteRun run_site(const TempDir& dir, const std::string& name, const std::vector<std::string>& sets = {},
             const std::string& world = "../worlds/failure_cases.yaml",
             const std::string& route = "../worlds/failure_cases_route.yaml") {
  std::vector<std::string> args = {"run", (share_dir() / "pipelines/slam_sim.yaml").string(),
                                   "--var", "WORLD=" + world, "--var", "ROUTE=" + route, "--var", "SEED=1",
                                   "--out", (dir / name).string(), "-q"};
  add_sets(args, sets);
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return {nlohmann::json::parse(read_file(dir / name / "metrics.json")),
          nlohmann::json::parse(read_file(dir / name / "map.json")), dir / name};
}

// Map walls on the bus's line.
int bus_walls(const nlohmann::json& map) {
  int n = 0;
  for (const auto& w : map["walls"]) {
    const auto& a = map["points"][w["points"][0].get<std::size_t>()];
    const auto& b = map["points"][w["points"][1].get<std::size_t>()];
    if (on_bus_line(a["x"], a["y"], b["x"], b["y"])) ++n;
  }
  return n;
}

double ate(const SiteRun& run) {
  const auto r = run_cli({"eval", "--est", (run.dir / "slam.tum").string(), "--gt",
                          (run.dir / "ground_truth.tum").string(), "--align", "se2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["ate_rmse_m"].get<double>();
}

}  // namespace

TEST(FeatureRepair, TheBusThatLeftIsUndoneByReplay) {
  TempDir dir("repair_bus");
  const SiteRun on = run_site(dir, "on");
  const SiteRun off = run_site(dir, "off", {"slam.params.bad_wall_scans=0"});

  // Without the judgement the bus stays in the map; with it, it does not.
  EXPECT_GE(bus_walls(off.map), 1);
  EXPECT_EQ(bus_walls(on.map), 0);

  // It was removed by going back, and the map file says where it was.
  const auto& slam = on.metrics["nodes"]["slam"];
  EXPECT_GE(slam["counters"]["repairs"].get<int>(), 1);
  bool replayed = false;
  for (const auto& r : slam["records"]["repairs"]) replayed = replayed || r["scans_replayed"].get<int>() > 100;
  EXPECT_TRUE(replayed);
  bool drawn = false;
  for (const auto& r : on.map["removed"]) drawn = drawn || on_bus_line(r["a"][0], r["a"][1], r["b"][0], r["b"][1]);
  EXPECT_TRUE(drawn);
  EXPECT_GE(slam["faults"]["bad_wall"].get<int>(), 1);
  EXPECT_EQ(slam["records"]["repairs"].size(), on.metrics["timing"]["stages"]["slam"]["repairs_ms"].size());
  // The map is right without it: the surveyed walls as well mapped.
  EXPECT_LT(on.map["walls"].size(), off.map["walls"].size());
  // The scans replayed went to the trajectory file as corrections, and the
  // trajectory is better for them (0.027 m against 0.034 m).
  EXPECT_GT(on.metrics["nodes"]["trajectory"]["counters"]["corrections"].get<int>(), 100);
  EXPECT_EQ(count_of(read_file(on.dir / "slam.tum"), "\n"), count_of(read_file(off.dir / "slam.tum"), "\n"));
  EXPECT_LT(ate(on), ate(off));
}

TEST(FeatureRepair, OffTakesBadWallsOutWithoutGoingBack) {
  TempDir dir("repair_off");
  const SiteRun run = run_site(dir, "in_place", {"slam.params.repair=off"});
  EXPECT_EQ(bus_walls(run.map), 0);
  const auto& repairs = run.metrics["nodes"]["slam"]["records"]["repairs"];
  ASSERT_GE(repairs.size(), 1u);
  for (const auto& r : repairs) EXPECT_EQ(r["scans_replayed"].get<int>(), 0);
}

TEST(FeatureRepair, TheEkfAndTheCompressedFilterRepairAlike) {
  TempDir dir("repair_ekf_cekf");
  const SiteRun c = run_site(dir, "cekf", {"slam.params.visible_map_max_walls=3", "slam.params.plain_map_max_walls=0"});
  const SiteRun e = run_site(dir, "ekf", {"slam.plugin=ekf"});
  EXPECT_GE(c.metrics["nodes"]["slam"]["counters"]["max_chain_depth"].get<int>(), 3);
  ASSERT_GE(c.metrics["nodes"]["slam"]["records"]["repairs"].size(), 1u);
  EXPECT_EQ(c.metrics["nodes"]["slam"]["records"]["repairs"], e.metrics["nodes"]["slam"]["records"]["repairs"]);
  EXPECT_EQ(read_file(c.dir / "slam.tum"), read_file(e.dir / "slam.tum"));
}
