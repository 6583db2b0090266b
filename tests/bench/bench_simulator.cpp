// Simulator costs: one 181-beam scan of mock town, and one simulated second
// of driving (every sensor). The whole-run real-time factor comes from
// `wallslam simulate --bench`.

#include <benchmark/benchmark.h>

#include "route.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

using namespace wallslam;

namespace {

const world::World& mock_town() {
  static const world::World w = world::load_world(test::share_dir() / "worlds/mock_town.yaml");
  return w;
}

void BM_ScanMockTown(benchmark::State& state) {
  sim::Simulation s(mock_town(), core::RobotModel(), {}, 1);
  for (auto _ : state) benchmark::DoNotOptimize(s.ideal_scan());
  state.SetItemsProcessed(state.iterations() * 181);
}
BENCHMARK(BM_ScanMockTown)->Unit(benchmark::kMicrosecond);

void BM_SimulatedSecondMockTown(benchmark::State& state) {
  const world::World& w = mock_town();
  sim::Route route = sim::load_route(test::share_dir() / "worlds/mock_town_route.yaml", w);
  sim::RouteFollower follower(route, core::RobotModel().base);
  sim::Simulation s(w, core::RobotModel(), {}, 1);
  sim::SensorSink none;
  for (auto _ : state) {
    const int64_t end = s.now_us() + 1000000;
    while (s.next_event_us() <= end) {
      const sim::Command c = follower.command(s.pose(), s.now_us() * 1e-6);
      s.set_command(c.v, c.w);
      s.step(none);
    }
  }
}
BENCHMARK(BM_SimulatedSecondMockTown)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
