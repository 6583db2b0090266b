// Ray casting against analytic cases, and the robot standing on the terrain.

#include <gtest/gtest.h>

#include <cmath>

#include "scene.hpp"
#include "terrain.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/tilt.hpp"

using namespace wallslam;
using geometry::deg2rad;

namespace {

world::World flat_world() {
  world::World w;
  w.bounds = {-50, -50, 50, 50};
  return w;
}

}  // namespace

TEST(SimRaycast, FlatWallAtKnownRangeAndAngle) {
  world::World w = flat_world();
  w.buildings.push_back({"b", {{10, -20}, {12, -20}, {12, 20}, {10, 20}}, 5.0});
  const sim::Terrain terrain(w);
  const sim::Scene scene(w, terrain);
  core::Rng rng(1);
  const Eigen::Vector3d o(0, 0, 0.5);
  for (double deg : {0.0, 20.0, -35.0, 60.0}) {
    const double a = deg2rad(deg);
    const sim::RayHit hit = scene.cast(o, {std::cos(a), std::sin(a), 0}, 40, 0, rng);
    EXPECT_EQ(hit.kind, sim::HitKind::Wall) << deg;
    EXPECT_NEAR(hit.range, 10 / std::cos(a), 1e-9) << deg;
  }
  // Beyond max range: no return. Away from the wall: nothing.
  EXPECT_EQ(scene.cast(o, {1, 0, 0}, 8, 0, rng).kind, sim::HitKind::None);
  EXPECT_EQ(scene.cast(o, {-1, 0, 0}, 40, 0, rng).kind, sim::HitKind::None);
  // Over the top of a 5 m wall.
  const Eigen::Vector3d up = Eigen::Vector3d(1, 0, 0.6).normalized();
  EXPECT_EQ(scene.cast(o, up, 40, 0, rng).kind, sim::HitKind::None);
}

TEST(SimRaycast, TwentyDegreeSlopeIsHitAtTheExpectedRange) {
  // Ground rising at 20 degrees along +x; a level beam 0.5 m above it.
  world::World w = flat_world();
  world::TerrainFeature plane;
  plane.kind = world::TerrainFeature::Kind::Plane;
  plane.gradient = {std::tan(deg2rad(20)), 0};
  w.terrain.push_back(plane);
  const sim::Terrain terrain(w);
  const sim::Scene scene(w, terrain);
  core::Rng rng(1);
  const sim::RayHit hit = scene.cast({0, 0, 0.5}, {1, 0, 0}, 40, 0, rng);
  EXPECT_EQ(hit.kind, sim::HitKind::Ground);
  EXPECT_NEAR(hit.range, 0.5 / std::tan(deg2rad(20)), 1e-3);
}

TEST(SimRaycast, BeamPitchedDownTwentyDegreesHitsFlatGround) {
  const world::World w = flat_world();
  const sim::Terrain terrain(w);
  const sim::Scene scene(w, terrain);
  core::Rng rng(1);
  const Eigen::Matrix3d r = geometry::rotation_zyx(0.3, deg2rad(20), 0);  // nose down
  const sim::RayHit hit = scene.cast({0, 0, 0.55}, r * Eigen::Vector3d(1, 0, 0), 40, 0, rng);
  EXPECT_EQ(hit.kind, sim::HitKind::Ground);
  EXPECT_NEAR(hit.range, 0.55 / std::sin(deg2rad(20)), 1e-9);
}

TEST(SimRaycast, SeeThroughFenceHitFraction) {
  world::World w = flat_world();
  w.fences.push_back({{{5, -10}, {5, 10}}, 2.0, 0.3});
  const sim::Terrain terrain(w);
  const sim::Scene scene(w, terrain);
  core::Rng rng(42);
  int hits = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double a = (i % 100 - 50) * 0.01;
    if (scene.cast({0, 0, 0.5}, {std::cos(a), std::sin(a), 0}, 40, 0, rng).kind == sim::HitKind::Fence) ++hits;
  }
  EXPECT_NEAR(double(hits) / n, 0.7, 0.015);
}

TEST(SimRaycast, MoverIsHitWhereItIsAtThatTime) {
  world::World w = flat_world();
  world::Mover bus;
  bus.length = 10;
  bus.width = 2;
  bus.height = 3;
  bus.path = {{0, {20, 0, 0}}, {10, {20, 0, 0}}, {20, {20, 40, 0}}};
  w.movers.push_back(bus);
  const sim::Terrain terrain(w);
  const sim::Scene scene(w, terrain);
  core::Rng rng(1);
  EXPECT_NEAR(scene.cast({0, 0, 0.5}, {1, 0, 0}, 40, 5, rng).range, 15, 1e-9);
  EXPECT_EQ(scene.cast({0, 0, 0.5}, {1, 0, 0}, 40, 20, rng).kind, sim::HitKind::None);
}

TEST(SimRaycast, ManyObstaclesAgreeWithBruteForce) {
  // The grid walk must return the nearest of all obstacles.
  world::World w = flat_world();
  core::Rng place(3);
  for (int i = 0; i < 60; ++i) {
    const geometry::Vec2 c(place.uniform(-40, 40), place.uniform(-40, 40));
    if (c.norm() < 3) continue;
    world::Box b;
    b.center = c;
    b.yaw = place.uniform(0, 3);
    b.length = place.uniform(0.5, 6);
    b.width = place.uniform(0.5, 3);
    b.height = 2;
    w.boxes.push_back(b);
  }
  const sim::Terrain terrain(w);
  const sim::Scene scene(w, terrain);
  core::Rng rng(1);
  for (int k = 0; k < 360; ++k) {
    const double a = deg2rad(k);
    const geometry::Vec2 d(std::cos(a), std::sin(a));
    double brute = 40;
    for (const auto& b : w.boxes)
      for (const auto& e : geometry::polygon_edges(b.outline()))
        if (auto t = geometry::ray_segment({0, 0}, d, e, 40)) brute = std::min(brute, *t);
    EXPECT_NEAR(scene.cast({0, 0, 0.5}, {d.x(), d.y(), 0}, 40, 0, rng).range, brute, 1e-9) << k;
  }
}

TEST(SimTerrain, BaseAttitudeMatchesTheTerrainNormal) {
  world::World w = flat_world();
  world::TerrainFeature plane;
  plane.kind = world::TerrainFeature::Kind::Plane;
  plane.gradient = {0.25, -0.15};
  w.terrain.push_back(plane);
  const sim::Terrain terrain(w);
  const Eigen::Vector3d normal = Eigen::Vector3d(-0.25, 0.15, 1).normalized();
  for (double yaw : {0.0, 0.7, 2.0, -2.5}) {
    const sim::Attitude a = terrain.attitude(3, 4, yaw, 0.55, 0.62);
    const Eigen::Matrix3d r = geometry::rotation_zyx(yaw, a.pitch, a.roll);
    EXPECT_NEAR(r.col(2).dot(normal), 1.0, 1e-9) << yaw;
    EXPECT_NEAR(a.z, terrain.height(3, 4), 1e-6);  // heights are stored as floats
  }
  // Facing straight uphill: pure pitch, nose up (negative).
  const double uphill = std::atan2(-0.15, 0.25);
  const sim::Attitude a = terrain.attitude(0, 0, uphill, 0.55, 0.62);
  EXPECT_NEAR(a.pitch, -std::atan(std::hypot(0.25, 0.15)), 1e-6);
  EXPECT_NEAR(a.roll, 0, 1e-6);
}

TEST(SimTerrain, AnalyticFeaturesShapeTheGround) {
  world::World w = flat_world();
  world::TerrainFeature ramp;
  ramp.kind = world::TerrainFeature::Kind::Ramp;
  ramp.from = {0, 0};
  ramp.to = {10, 0};
  ramp.rise = 5;
  ramp.edge = 1;
  w.terrain.push_back(ramp);
  world::TerrainFeature hole;
  hole.kind = world::TerrainFeature::Kind::Hill;
  hole.center = {-20, -20};
  hole.radius = 1;
  hole.height = -0.5;
  w.terrain.push_back(hole);
  const sim::Terrain terrain(w);
  EXPECT_NEAR(terrain.height(-10, 3), 0, 1e-6);
  EXPECT_NEAR(terrain.height(5, 3), 2.5, 1e-6);
  EXPECT_NEAR(terrain.height(30, 3), 5, 1e-6);
  EXPECT_NEAR(terrain.gradient(5, 3).x(), 0.5, 1e-6);
  EXPECT_NEAR(terrain.height(-20, -20), -0.5, 1e-3);
}

TEST(SimRaycast, ARayAlongACoarseCellBorderStillReachesTheGround) {
  // The terrain skips coarse cells (15 samples of 0.25 m) the ray passes
  // above; x = 0 is one of their borders. A ray leaving it at 1e-10 rad
  // once sat on the border, advancing by nothing.
  world::World w = flat_world();
  w.terrain_resolution = 0.25;
  world::TerrainFeature plane;
  plane.kind = world::TerrainFeature::Kind::Plane;
  plane.gradient = {0, std::tan(deg2rad(5))};
  w.terrain.push_back(plane);
  const sim::Terrain terrain(w);
  for (double dx : {-1e-10, 1e-10, -1e-7, 0.0}) {
    const auto s = terrain.intersect({0, 0, 1}, Eigen::Vector3d(dx, 1, 0).normalized(), 40);
    ASSERT_TRUE(s.has_value()) << dx;
    EXPECT_NEAR(*s, 1 / std::tan(deg2rad(5)), 0.05) << dx;
  }
}
