// map.json: what a filter's map message becomes on disk, read back, and the
// errors for files that are not maps.

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "wallslam/error.hpp"
#include "wallslam/map/map_file.hpp"

using namespace wallslam;
using namespace wallslam::test;

namespace {

core::msgs::map_t corner_map() {
  core::msgs::map_t m{};
  m.utime = 42;
  m.complete = 1;
  m.chain_depth = 1;
  m.global_updates = 2;
  for (int i = 0; i < 3; ++i) {
    core::msgs::map_point_t p{};
    p.id = 10 + i;
    p.x = i;
    p.y = i == 2 ? 5 : 0;
    p.cov[0] = 0.01;
    p.cov[1] = 0.002;
    p.cov[2] = 0.03;
    m.points.push_back(p);
  }
  m.npoints = 3;
  // Two walls sharing point 11: a corner.
  core::msgs::map_wall_t a{}, b{};
  a.id = 0, a.p0 = 10, a.p1 = 11, a.end_real[1] = 1, a.observations = 7;
  b.id = 1, b.p0 = 11, b.p1 = 12, b.end_real[0] = 1, b.observations = 3;
  m.walls = {a, b};
  m.nwalls = 2;
  return m;
}

std::string read_error(const std::string& text) {
  TempDir dir("map_file");
  write_file(dir / "m.json", text);
  try {
    map::read_map_file(dir / "m.json");
  } catch (const core::InputError& e) {
    return e.problem();
  }
  return "";
}

}  // namespace

TEST(MapFile, RoundTripKeepsCornersAsSharedIndices) {
  TempDir dir("map_file_rt");
  const map::MapFile f = map::map_from_message(corner_map());
  ASSERT_EQ(f.walls.size(), 2u);
  EXPECT_EQ(f.walls[0].points[1], f.walls[1].points[0]);  // the shared corner
  write_file(dir / "map.json", map::map_to_json(f));
  const map::MapFile g = map::read_map_file(dir / "map.json");
  ASSERT_EQ(g.points.size(), 3u);
  EXPECT_EQ(g.points[2].id, 12);
  EXPECT_DOUBLE_EQ(g.points[1].cov(0, 1), 0.002);
  EXPECT_EQ(g.walls[1].points[0], 1);
  EXPECT_TRUE(g.walls[0].end_real[1]);
  EXPECT_EQ(g.walls[0].observations, 7);
  EXPECT_EQ(g.global_updates, 2);
  EXPECT_EQ(map::map_to_json(g), map::map_to_json(f));
}

TEST(MapFile, BadFilesNameTheProblem) {
  EXPECT_NE(read_error("{ not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(read_error("{\"format\": \"other\"}").find("not a wallslam map"), std::string::npos);
  EXPECT_EQ(read_error("{\"format\": \"wallslam-map\", \"walls\": []}"), "missing key 'points'");
  EXPECT_EQ(read_error("{\"format\": \"wallslam-map\", \"points\": [], \"walls\": [{\"id\": 0, \"points\": [0, 1]}]}"),
            "point index 0 is not in 'points' (0..0)");
}

TEST(MapFile, RemovedWallsRoundTripAndAreCheckedOnReading) {
  TempDir dir("map_file_removed");
  core::msgs::map_t m = corner_map();
  core::msgs::removed_wall_t r{};
  r.id = 5, r.x0 = 1, r.y0 = 2, r.x1 = 13, r.y1 = 2.5, r.utime = 7000000;
  m.removed = {r};
  m.nremoved = 1;
  const map::MapFile f = map::map_from_message(m);
  ASSERT_EQ(f.removed.size(), 1u);
  write_file(dir / "map.json", map::map_to_json(f));
  const map::MapFile g = map::read_map_file(dir / "map.json");
  ASSERT_EQ(g.removed.size(), 1u);
  EXPECT_EQ(g.removed[0].id, 5);
  EXPECT_DOUBLE_EQ(g.removed[0].b.y(), 2.5);
  EXPECT_EQ(g.removed[0].utime, 7000000);
  // A map without removed walls has no "removed" key (older files read alike).
  EXPECT_EQ(map::map_to_json(map::map_from_message(corner_map())).find("removed"), std::string::npos);
  EXPECT_EQ(read_error("{\"format\": \"wallslam-map\", \"points\": [], \"walls\": [], \"removed\": [{\"id\": 1, "
                       "\"a\": [0, 0], \"b\": [1]}]}"),
            "'b' must be [x, y]");
}
