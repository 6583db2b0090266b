// The city generator and the world writer: a city is what its options say,
// the same every time, drivable along its route, and written to a world file
// that reads back to the same city.

#include <gtest/gtest.h>

#include "city_generator.hpp"
#include "route.hpp"
#include "test_support.hpp"
#include "world_writer.hpp"

using namespace wallslam;
using wallslam::test::TempDir;

namespace {

world::CityOptions small_city(uint64_t seed) {
  world::CityOptions o;
  o.width = 400;
  o.height = 300;
  o.buildings = 30;
  o.seed = seed;
  return o;
}

double route_distance(const std::vector<geometry::Vec2>& route, const geometry::Vec2& p) {
  double d = 1e300;
  for (std::size_t i = 1; i < route.size(); ++i) d = std::min(d, geometry::point_segment_distance(p, {route[i - 1], route[i]}));
  return d;
}

// The nearest approach of the route to a polygon's boundary (or 0 when it enters).
double route_clearance(const std::vector<geometry::Vec2>& route, const geometry::Polygon& poly) {
  double d = 1e300;
  for (const auto& v : poly) d = std::min(d, route_distance(route, v));
  for (std::size_t i = 1; i < route.size(); ++i)
    for (const auto& e : geometry::polygon_edges(poly)) {
      if (geometry::segments_intersect({route[i - 1], route[i]}, e)) return 0;
      d = std::min({d, geometry::point_segment_distance(route[i - 1], e), geometry::point_segment_distance(route[i], e)});
    }
  return d;
}

}  // namespace

TEST(CityGenerator, OptionsOutOfRangeAreNamed) {
  EXPECT_EQ(world::check_city_options(small_city(1)), "");
  world::CityOptions o = small_city(1);
  o.width = 50;
  EXPECT_NE(world::check_city_options(o).find("100 m to 5000 m"), std::string::npos);
  o = small_city(1);
  o.buildings = 0;
  EXPECT_NE(world::check_city_options(o).find("--buildings must be 1 to"), std::string::npos);
  o.buildings = 100000;
  EXPECT_NE(world::check_city_options(o).find("--buildings"), std::string::npos);
  o = small_city(1);
  o.street_width = 40;
  EXPECT_NE(world::check_city_options(o).find("--street-width"), std::string::npos);
}

TEST(CityGenerator, HasTheBuildingsAskedForInsideTheSite) {
  const world::City city = world::generate_city(small_city(2));
  EXPECT_EQ(city.world.buildings.size(), 30u);
  for (const auto& b : city.world.buildings)
    for (const auto& v : b.footprint) EXPECT_TRUE(city.world.bounds.contains(v)) << b.name;
  EXPECT_GT(city.world.survey_walls().size(), 4 * 30u);
  EXPECT_FALSE(city.world.boxes.empty());
  EXPECT_FALSE(city.world.movers.empty());
  EXPECT_GT(city.world.terrain.size(), 3u);
}

TEST(CityGenerator, SameOptionsSameCityAnotherSeedAnother) {
  const std::string a = world::world_yaml(world::generate_city(small_city(5)).world);
  EXPECT_EQ(a, world::world_yaml(world::generate_city(small_city(5)).world));
  EXPECT_NE(a, world::world_yaml(world::generate_city(small_city(6)).world));
}

TEST(CityGenerator, TheRouteStartsAtTheStartAndKeepsClearOfEverything) {
  const world::City city = world::generate_city(small_city(3));
  ASSERT_GE(city.route.size(), 4u);
  EXPECT_NEAR((city.route.front() - geometry::Vec2(city.world.start.x, city.world.start.y)).norm(), 0, 1e-9);
  const world::CityOptions o = small_city(3);
  // The robot (0.8 m wide) drives the centre line; pure pursuit cuts the
  // corners by less than a metre.
  for (const auto& b : city.world.buildings)
    EXPECT_GE(route_clearance(city.route, b.footprint), o.street_width / 2) << b.name;
  for (const auto& b : city.world.boxes) EXPECT_GE(route_clearance(city.route, b.outline()), 2.0) << b.kind;
  for (const auto& m : city.world.movers)
    for (double t : {0.0, m.path[1].t, (m.path[1].t + m.path[2].t) / 2})
      EXPECT_GE(route_clearance(city.route, m.box_at(t).outline()), 2.0) << m.name << " at " << t;
  for (const auto& f : city.world.fences)
    for (std::size_t i = 1; i < f.points.size(); ++i)
      EXPECT_GE(route_clearance(city.route, {f.points[i - 1], f.points[i]}), o.street_width / 2);
}

TEST(CityGenerator, TheRouteDrivesPastEveryBuilding) {
  const world::City city = world::generate_city(small_city(4));
  for (const auto& b : city.world.buildings) {
    double nearest = 1e300;
    for (const auto& v : b.footprint) nearest = std::min(nearest, route_distance(city.route, v));
    EXPECT_LT(nearest, 30.0) << b.name << " is out of the laser's sight from every street";
  }
  // Every street once: the east-west ones, then the north-south ones.
  double east_west = 0, north_south = 0;
  for (std::size_t i = 1; i < city.route.size(); ++i) {
    const geometry::Vec2 d = city.route[i] - city.route[i - 1];
    (std::abs(d.x()) > std::abs(d.y()) ? east_west : north_south) += d.norm();
  }
  EXPECT_GT(east_west, 3 * 300);  // at least 4 streets across a 400 m site, less its margins
  EXPECT_GT(north_south, 4 * 200);
}

TEST(CityGenerator, TheWrittenFilesReadBackToTheSameCity) {
  TempDir dir("city_round_trip");
  const world::CityOptions o = small_city(7);
  const world::City city = world::generate_city(o);
  const std::string text = world::world_yaml(city.world, "a test city\nsecond line");
  EXPECT_EQ(text.rfind("# a test city\n# second line\n", 0), 0u);
  test::write_file(dir / "c.yaml", text);
  test::write_file(dir / "c_route.yaml", world::city_route_yaml(city, o, "c.yaml"));
  const world::World back = world::load_world(dir / "c.yaml");
  ASSERT_EQ(back.buildings.size(), city.world.buildings.size());
  for (std::size_t i = 0; i < back.buildings.size(); ++i)
    for (std::size_t k = 0; k < back.buildings[i].footprint.size(); ++k)
      EXPECT_LT((back.buildings[i].footprint[k] - city.world.buildings[i].footprint[k]).norm(), 0.01);
  EXPECT_EQ(back.boxes.size(), city.world.boxes.size());
  EXPECT_EQ(back.movers.size(), city.world.movers.size());
  EXPECT_EQ(back.vegetation.size(), city.world.vegetation.size());
  EXPECT_EQ(back.fences.size(), city.world.fences.size());
  EXPECT_EQ(back.terrain.size(), city.world.terrain.size());
  // Written again, the read-back world is the same text: nothing is lost.
  EXPECT_EQ(world::world_yaml(back, "a test city\nsecond line"), text);
  const sim::Route route = sim::load_route(dir / "c_route.yaml", back);
  EXPECT_EQ(route.waypoints.size(), city.route.size());
  EXPECT_NEAR(route.length(), city.route_length(), 0.1);
  EXPECT_DOUBLE_EQ(route.speed, o.speed);
}

TEST(CityGenerator, TheShippedCityIsWhatItsCommandMakes) {
  const auto shipped = test::share_dir() / "worlds/city_1km.yaml";
  const world::World w = world::load_world(shipped);
  EXPECT_GE(w.buildings.size(), 250u);
  EXPECT_GE(w.bounds.xmax - w.bounds.xmin, 1000);
  world::CityOptions o;
  o.buildings = static_cast<int>(w.buildings.size());
  o.seed = w.seed;
  const world::City city = world::generate_city(o);
  const std::string text = test::read_file(shipped);
  // The header names the command; what follows is the generator's output.
  EXPECT_NE(text.find("--generate-city 1000x1000 --buildings " + std::to_string(o.buildings)), std::string::npos);
  EXPECT_EQ(text.substr(text.find("\nname: ") + 1), world::world_yaml(city.world));
  EXPECT_GE(city.route_length(), 10000);
  const sim::Route route = sim::load_route(test::share_dir() / "worlds/city_1km_route.yaml", w);
  EXPECT_NEAR(route.length(), city.route_length(), 1.0);
}
