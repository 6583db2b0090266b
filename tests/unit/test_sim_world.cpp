#include <gtest/gtest.h>

#include "test_support.hpp"
#include "wallslam/error.hpp"
#include "world.hpp"

using namespace wallslam;
using wallslam::test::TempDir;
using wallslam::test::write_file;

namespace {

std::string load_error(const std::string& text) {
  TempDir dir("sim_world");
  write_file(dir / "w.yaml", text);
  try {
    world::load_world(dir / "w.yaml");
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    return msg.substr(msg.find("w.yaml"));
  }
  return "";
}

const char* kHead = "name: w\nbounds: [-20, -20, 20, 20]\nstart: { x: 0, y: 0 }\n";

}  // namespace

TEST(SimWorld, ShippedWorldsLoad) {
  for (const char* name : {"test_yard", "mock_town", "lab_building"}) {
    const world::World w = world::load_world(test::share_dir() / "worlds" / (std::string(name) + ".yaml"));
    EXPECT_EQ(w.name, name);
    EXPECT_FALSE(w.buildings.empty());
  }
  const world::World town = world::load_world(test::share_dir() / "worlds/mock_town.yaml");
  EXPECT_EQ(town.buildings.size(), 18u);
  EXPECT_NEAR(town.bounds.xmax - town.bounds.xmin, 200, 1e-9);
  EXPECT_FALSE(town.movers.empty());
  const world::World lab = world::load_world(test::share_dir() / "worlds/lab_building.yaml");
  EXPECT_FALSE(lab.fences.empty());
  EXPECT_FALSE(lab.no_go.empty());
  EXPECT_FALSE(lab.plants.empty());
}

TEST(SimWorld, SurveyWallsAreTheBuildingOutlines) {
  const world::World w = world::load_world(test::share_dir() / "worlds/test_yard.yaml");
  EXPECT_EQ(w.survey_walls().size(), 4u + 6u);  // a box and an L
}

TEST(SimWorld, SelfIntersectingFootprint) {
  const std::string e = load_error(std::string(kHead) +
                                   "buildings:\n  - { name: bow, footprint: [[5, 5], [9, 9], [9, 5], [5, 9]] }\n");
  EXPECT_EQ(e, "w.yaml:5:29: buildings[0] (bow).footprint: edges 0 and 2 cross (the polygon intersects itself)");
}

TEST(SimWorld, StartInsideABuilding) {
  const std::string e = load_error(std::string(kHead) + "buildings:\n  - { name: home, rect: [-2, -2, 2, 2] }\n");
  EXPECT_EQ(e, "w.yaml:3:8: start: the robot starts inside (or against) building 'home'");
}

TEST(SimWorld, UnknownKeysAndBadValues) {
  EXPECT_EQ(load_error(std::string(kHead) + "bildings: []\n"),
            "w.yaml:4:1: world.bildings: unknown key (did you mean 'buildings'?)");
  EXPECT_EQ(load_error(std::string(kHead) + "fences:\n  - { points: [[1, 5], [3, 5]], see_through: 1.5 }\n"),
            "w.yaml:5:46: fences[0].see_through: must be between 0 and 1");
  EXPECT_EQ(load_error(std::string(kHead) + "terrain:\n  features:\n    - { type: hil, center: [1, 1] }\n"),
            "w.yaml:6:15: terrain.features[0].type: unknown terrain feature 'hil' (did you mean 'hill'?); "
            "expected ramp, hill, undulation, ruts, rough or plane");
  EXPECT_EQ(load_error("name: w\nbounds: [5, 5, 1, 1]\nstart: { x: 0, y: 0 }\n"),
            "w.yaml:2:9: bounds: expected [xmin, ymin, xmax, ymax] with min < max");
  EXPECT_EQ(load_error(std::string(kHead) + "movers:\n  - { size: [1, 1, 1], path: [[5, 0, 0, 0], [2, 1, 1, 0]] }\n"),
            "w.yaml:5:45: movers[0].path: times must increase");
}

TEST(SimWorld, MoverFollowsItsTimedPath) {
  world::Mover m;
  m.path = {{0, {0, 0, 0}}, {10, {10, 0, 0}}, {20, {10, 10, 1.0}}};
  EXPECT_NEAR(m.box_at(-5).center.x(), 0, 1e-12);
  EXPECT_NEAR(m.box_at(5).center.x(), 5, 1e-12);
  EXPECT_NEAR(m.box_at(15).center.y(), 5, 1e-12);
  EXPECT_NEAR(m.box_at(15).yaw, 0.5, 1e-12);
  EXPECT_NEAR(m.box_at(99).center.y(), 10, 1e-12);
}
