// What a scan update costs the EKF and the compressed EKF as the map grows
// (50 to 5,000 walls), and what a global update and a single-feature move-up
// cost at chain depths 1, 3 and 10.
//
// The map: buildings of 10 walls each, their corners shared (a wall is a
// pair of point ids), laid out along a street; the robot stands at the start
// and sees the walls of the first building. A scan: one prediction, the line
// updates of 6 walls and 2 endpoint bearings, as the front end does them.

#include <benchmark/benchmark.h>

#include <memory>
#include <optional>

#include "cekf_backend.hpp"
#include "ekf_backend.hpp"
#include "measurement_models.hpp"

using namespace wallslam;
using filters::Vec2;

namespace {

constexpr int kWallsPerBuilding = 10;

struct MapLayout {
  std::vector<Vec2> points;
  std::vector<std::pair<int, int>> walls;  // indices into points
};

// n walls: closed 10-gons of radius 6 m, 20 m apart along x.
MapLayout layout(int n) {
  MapLayout m;
  for (int b = 0; b * kWallsPerBuilding < n; ++b) {
    const int first = static_cast<int>(m.points.size());
    const int k = std::min(kWallsPerBuilding, n - b * kWallsPerBuilding);
    for (int i = 0; i < kWallsPerBuilding; ++i) {
      const double a = 2 * M_PI * i / kWallsPerBuilding;
      m.points.push_back(Vec2(8 + 20.0 * b + 6 * std::cos(a), 6 * std::sin(a)));
    }
    for (int i = 0; i < k; ++i) m.walls.push_back({first + i, first + (i + 1) % kWallsPerBuilding});
  }
  return m;
}

// Puts every point of the layout into the filter at once (the state a long
// run leaves behind), correlated with the pose.
std::vector<int> fill(filters::FilterBackend& f, const MapLayout& m) {
  f.reset({0, 0, 0}, Eigen::Vector3d(0.01, 0.01, 1e-4).asDiagonal());
  const Eigen::Index k = static_cast<Eigen::Index>(2 * m.points.size());
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(k, 3);
  for (Eigen::Index i = 0; i < k / 2; ++i) g.block<2, 2>(2 * i, 0).setIdentity();
  return f.add_points(m.points, g, 0.04 * Eigen::MatrixXd::Identity(k, k), filters::InitMethod::Full, 0);
}

filters::SensorGeometry level_laser() {
  filters::SensorGeometry g;
  g.mount_x = 0.35;
  g.mount_z = 0.55;
  return g;
}

// One scan: predict, then 6 wall lines and 2 end bearings near the robot.
void scan_update(filters::FilterBackend& f, const MapLayout& m, const std::vector<int>& ids) {
  f.predict({0.0, 0.0, 0.0}, Eigen::Vector3d(1e-4, 1e-5, 1e-6).asDiagonal());
  const filters::SensorGeometry g = level_laser();
  const Eigen::Matrix2d r = Eigen::Vector2d(1e-4, 1e-5).asDiagonal();
  for (int w = 0; w < 6; ++w) {
    const int a = ids[static_cast<std::size_t>(m.walls[static_cast<std::size_t>(w)].first)];
    const int b = ids[static_cast<std::size_t>(m.walls[static_cast<std::size_t>(w)].second)];
    f.activate({a, b});
    const auto pred = filters::predict_wall(f.pose(), f.point(a), f.point(b), g);
    if (!pred.valid) continue;
    f.update({a, b}, Eigen::Vector2d(0.001, -0.0005), pred.jacobian, r);
  }
  for (int e = 0; e < 2; ++e) {
    const int p = ids[static_cast<std::size_t>(m.walls[static_cast<std::size_t>(e)].first)];
    const auto pred = filters::predict_bearing(f.pose(), f.point(p), g);
    Eigen::VectorXd nu(1);
    nu << 0.0005;
    f.update({p}, nu, pred.jacobian, Eigen::MatrixXd::Constant(1, 1, 1e-5));
  }
}

void BM_ScanUpdate_Ekf(benchmark::State& state) {
  const MapLayout m = layout(static_cast<int>(state.range(0)));
  filters::EkfBackend f;
  const auto ids = fill(f, m);
  for (auto _ : state) scan_update(f, m, ids);
  state.counters["walls"] = static_cast<double>(m.walls.size());
  state.counters["states"] = static_cast<double>(f.state_size());
}

void BM_ScanUpdate_Cekf(benchmark::State& state) {
  const MapLayout m = layout(static_cast<int>(state.range(0)));
  filters::CekfOptions o;
  o.visible_map_max_points = 1 << 20;  // keep the one visible map
  filters::CekfBackend f(o);
  const auto ids = fill(f, m);
  f.start_new_visible_map();  // the map below, the first building brought up by its first scan
  scan_update(f, m, ids);
  for (auto _ : state) scan_update(f, m, ids);
  state.counters["walls"] = static_cast<double>(m.walls.size());
  state.counters["visible_points"] = f.visible_points();
}

// A chain of `depth` local maps above the full map, each having seen the
// first building for a few scans; the last building's first point waits at
// the bottom.
std::unique_ptr<filters::CekfBackend> chain(const MapLayout& m, int depth, std::vector<int>& ids) {
  filters::CekfOptions o;
  o.visible_map_max_points = 1 << 20;
  o.max_chain_depth = 1000;
  auto f = std::make_unique<filters::CekfBackend>(o);
  ids = fill(*f, m);
  for (int d = 0; d < depth; ++d) {
    f->start_new_visible_map();
    for (int s = 0; s < 3; ++s) scan_update(*f, m, ids);
  }
  return f;
}

void BM_GlobalUpdate(benchmark::State& state) {
  const MapLayout m = layout(static_cast<int>(state.range(0)));
  std::vector<int> ids;
  const auto base = chain(m, static_cast<int>(state.range(1)), ids);
  std::optional<filters::CekfBackend> f;
  for (auto _ : state) {
    state.PauseTiming();
    f.reset();  // copies are made and freed untimed
    f.emplace(*base);
    state.ResumeTiming();
    f->global_update();
    benchmark::DoNotOptimize(f->pose());
  }
  state.counters["walls"] = static_cast<double>(m.walls.size());
  state.counters["depth"] = static_cast<double>(base->chain_depth());
}

void BM_MoveUp(benchmark::State& state) {
  const MapLayout m = layout(static_cast<int>(state.range(0)));
  std::vector<int> ids;
  const auto base = chain(m, static_cast<int>(state.range(1)), ids);
  const int far = ids.back();
  std::optional<filters::CekfBackend> f;
  for (auto _ : state) {
    state.PauseTiming();
    f.reset();
    f.emplace(*base);
    state.ResumeTiming();
    f->activate({far});
    benchmark::DoNotOptimize(f->point(far));
  }
  state.counters["walls"] = static_cast<double>(m.walls.size());
  state.counters["depth"] = static_cast<double>(base->chain_depth());
}

}  // namespace

// 5,000 walls: the map size a drive through the 1 km city ends with (the
// EKF's covariance alone is 800 MB there; the smoke test leaves it out).
BENCHMARK(BM_ScanUpdate_Ekf)->Arg(50)->Arg(200)->Arg(1000)->Arg(2000)->Arg(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanUpdate_Cekf)->Arg(50)->Arg(200)->Arg(1000)->Arg(2000)->Arg(5000)->Unit(benchmark::kMicrosecond);
// Each iteration first copies the chain, untimed: a fixed number of them,
// or Google Benchmark runs thousands of copies to time a 30 us move-up.
BENCHMARK(BM_GlobalUpdate)->Args({1000, 1})->Args({1000, 3})->Args({1000, 10})->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MoveUp)->Args({1000, 1})->Args({1000, 3})->Args({1000, 10})->Iterations(50)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
