// Time to extract walls from one 181-beam scan: the range-weighted Hough
// extractor (tracked + map + one new wall per scan) against OpenCV's point-set
// Hough and split-and-merge, each with the same segmentation and refit, on
// the same scans of mock town.

#include <benchmark/benchmark.h>

#include "endpoint_detector.hpp"
#include "route.hpp"
#include "simulation.hpp"
#include "support/wall_baselines.hpp"
#include "test_support.hpp"
#include "wall_extractor.hpp"
#include "wall_messages.hpp"
#include "wallslam/geometry/tilt.hpp"

using namespace wallslam;

namespace {

struct ScanCase {
  features::ScanPoints points;
  geometry::Pose2 motion;
  Eigen::Vector2d offset;
  features::Prior prior;
};

// 600 consecutive scans of mock town (tracking needs consecutive scans),
// from the descent into the streets on: scans 1,100 to 1,700 of the route.
const std::vector<ScanCase>& scans() {
  static const std::vector<ScanCase> cases = [] {
    const world::World world = world::load_world(test::share_dir() / "worlds/mock_town.yaml");
    sim::RouteFollower follower(sim::load_route(test::share_dir() / "worlds/mock_town_route.yaml", world),
                                core::RobotModel().base);
    sim::Simulation s(world, core::RobotModel(), {}, 1);
    std::map<int64_t, sim::BaseState> taken;
    std::vector<core::msgs::laser_scan_t> delivered;
    sim::SensorSink sink;
    sink.scan_taken = [&](int64_t t, const sim::BaseState& b) { taken[t] = b; };
    sink.scan = [&](const core::msgs::laser_scan_t& m) { delivered.push_back(m); };
    std::vector<features::PriorWall> survey;
    int id = 0;
    for (const auto& w : world.survey_walls()) survey.push_back({id++, w.a, w.b});
    std::vector<ScanCase> out;
    geometry::Pose2 last;
    while (delivered.size() < 1700 && !follower.done()) {
      const auto c = follower.command(s.pose(), s.now_us() * 1e-6);
      s.set_command(c.v, c.w);
      s.step(sink);
    }
    for (std::size_t i = 1100; i < delivered.size(); ++i) {
      const auto& b = taken.at(delivered[i].utime);
      ScanCase sc;
      sc.points = features::ScanPoints::from_scan(delivered[i], b.attitude.pitch, b.attitude.roll);
      const geometry::Pose2 pose{b.x, b.y, b.yaw};
      sc.motion = pose.relative_to(last);
      last = pose;
      sc.offset = geometry::mount_horizontal_offset({0.35, 0, 0.55}, b.attitude.pitch, b.attitude.roll);
      sc.prior.pose = pose;
      sc.prior.cov = Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal();
      for (const auto& w : survey)
        if ((w.p0 - pose.position()).norm() < 60) sc.prior.walls.push_back(w);
      out.push_back(std::move(sc));
    }
    return out;
  }();
  return cases;
}

void BM_RangeWeightedHough(benchmark::State& state) {
  scans();  // generated outside the timing
  const bool with_prior = state.range(0) != 0;
  features::WallExtractor extractor;
  std::size_t i = 0, walls = 0;
  for (auto _ : state) {
    const ScanCase& c = scans()[i++ % scans().size()];
    const auto found = extractor.extract(c.points, c.motion, c.offset, with_prior ? &c.prior : nullptr);
    walls += found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["walls_per_scan"] = double(walls) / double(state.iterations());
}
BENCHMARK(BM_RangeWeightedHough)->Arg(1)->Arg(0)->ArgName("prior")->Unit(benchmark::kMicrosecond);

void BM_RangeWeightedHoughWithEndpoints(benchmark::State& state) {
  features::WallExtractor extractor;
  std::size_t i = 0;
  for (auto _ : state) {
    const ScanCase& c = scans()[i++ % scans().size()];
    std::vector<core::msgs::wall_observation_t> walls;
    for (const auto& f : extractor.extract(c.points, c.motion, c.offset, &c.prior)) walls.push_back(features::to_message(f));
    features::detect_endpoints(c.points, walls);
    benchmark::DoNotOptimize(walls.data());
  }
}
BENCHMARK(BM_RangeWeightedHoughWithEndpoints)->Unit(benchmark::kMicrosecond);

void BM_OpenCvHoughPointSetRefit(benchmark::State& state) {
  std::size_t i = 0, walls = 0;
  for (auto _ : state) {
    const ScanCase& c = scans()[i++ % scans().size()];
    const auto found = bench::opencv_hough_walls(c.points, 8, {});
    walls += found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["walls_per_scan"] = double(walls) / double(state.iterations());
}
BENCHMARK(BM_OpenCvHoughPointSetRefit)->Unit(benchmark::kMicrosecond);

void BM_SplitAndMergeRefit(benchmark::State& state) {
  std::size_t i = 0, walls = 0;
  for (auto _ : state) {
    const ScanCase& c = scans()[i++ % scans().size()];
    const auto found = bench::split_and_merge_walls(c.points, 0.05, 6, {});
    walls += found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["walls_per_scan"] = double(walls) / double(state.iterations());
}
BENCHMARK(BM_SplitAndMergeRefit)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
