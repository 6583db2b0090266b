// The wall extractor and endpoint detector on synthetic scans from the
// simulator's ray caster: a room, a corner, a fence in front of a wall, a
// downslope whose tilted scan hits the ground, two collinear walls with a gap.

#include <gtest/gtest.h>

#include <cmath>

#include "endpoint_detector.hpp"
#include "hough.hpp"
#include "line_fit.hpp"
#include "simulation.hpp"
#include "wall_extractor.hpp"
#include "wall_messages.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/tilt.hpp"
#include "wallslam/random.hpp"

using namespace wallslam;
using features::Line;
using features::Vec2;

namespace {

world::World empty_world() {
  world::World w;
  w.bounds = {-60, -60, 60, 60};
  return w;
}

world::Building box(const std::string& name, double x0, double y0, double x1, double y1) {
  return {name, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 5.0};
}

// Drives straight at `speed` from the world's start and extracts walls from
// each scan (ideal ranges plus the laser's noise), returning the last scan's
// walls with endpoints.
struct Drive {
  std::vector<core::msgs::wall_observation_t> walls;
  features::ScanPoints points;
  int scans = 0;
};

// `nan_every` > 0: every that many beams reads NaN (a laser's dropouts).
Drive drive(const world::World& world, int scans, double speed = 0.5, double yaw_rate = 0.0, int nan_every = 0) {
  sim::Simulation s(world, core::RobotModel(), {}, 3);
  features::WallExtractor extractor;
  geometry::Pose2 last = s.pose();
  Drive d;
  core::Rng noise(5);
  sim::SensorSink none;
  for (int k = 0; k < scans; ++k) {
    const int64_t next = s.now_us() + 200000;
    s.set_command(speed, yaw_rate);
    while (s.now_us() < next) s.step(none);
    core::msgs::laser_scan_t scan = s.ideal_scan();
    for (auto& r : scan.ranges)
      if (r < scan.range_max) r += static_cast<float>(noise.normal(0, 0.01));
    if (nan_every > 0)
      for (std::size_t i = 0; i < scan.ranges.size(); i += static_cast<std::size_t>(nan_every)) scan.ranges[i] = NAN;
    const auto& a = s.base().attitude;
    d.points = features::ScanPoints::from_scan(scan, a.pitch, a.roll);
    const geometry::Pose2 pose = s.pose();
    const Vec2 offset = geometry::mount_horizontal_offset({0.35, 0, 0.55}, a.pitch, a.roll);
    d.walls.clear();
    for (const auto& f : extractor.extract(d.points, pose.relative_to(last), offset, nullptr))
      d.walls.push_back(features::to_message(f));
    features::detect_endpoints(d.points, d.walls);
    last = pose;
    ++d.scans;
  }
  return d;
}

// The line of world segment a-b in the scan plane of a level robot at `pose`.
Line truth_line(const geometry::Pose2& pose, Vec2 a, Vec2 b) {
  const geometry::Pose2 laser = pose.compose({0.35, 0, 0});
  a = laser.inverse_transform(a);
  b = laser.inverse_transform(b);
  const Vec2 d = b - a;
  return Line::normalized(Vec2(-d.y(), d.x()).normalized().dot(a), std::atan2(d.x(), -d.y()));
}

const core::msgs::wall_observation_t* find(const std::vector<core::msgs::wall_observation_t>& walls, const Line& l) {
  for (const auto& w : walls)
    if (std::abs(w.rho - l.rho) < 0.1 && std::abs(geometry::angle_diff(w.alpha, l.alpha)) < 0.03) return &w;
  return nullptr;
}

}  // namespace

TEST(LineFit, CovarianceMatchesMonteCarlo) {
  core::Rng rng(1);
  const Line truth{4.0, 0.3};
  const int runs = 4000;
  Eigen::Vector2d mean(0, 0);
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d model = Eigen::Matrix2d::Zero();  // the fits' own covariances, averaged
  for (int r = 0; r < runs; ++r) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 30; ++i) {
      const double t = -1.0 + 0.2 * i;  // a 6 m wall, off-centre from the foot of the normal
      pts.push_back(truth.rho * truth.normal() + (t + 2.0) * truth.direction() + rng.normal(0, 0.02) * truth.normal());
    }
    const auto fit = features::fit_line(pts, 0.0);
    const Eigen::Vector2d e(fit.line.rho - truth.rho, geometry::angle_diff(fit.line.alpha, truth.alpha));
    mean += e;
    second += e * e.transpose();
    model += fit.cov / runs;
  }
  mean /= runs;
  const Eigen::Matrix2d cov = second / runs - mean * mean.transpose();
  EXPECT_NEAR(cov(0, 0) / model(0, 0), 1.0, 0.1);
  EXPECT_NEAR(cov(1, 1) / model(1, 1), 1.0, 0.1);
  EXPECT_NEAR(cov(0, 1) / model(0, 1), 1.0, 0.15);
}

TEST(LineFit, TiltMappingAgreesWithFittingInTheTiltedPlane) {
  const Eigen::Matrix2d a = geometry::tilt_map(0.3, -0.1);
  std::vector<Vec2> h, q;
  for (int i = 0; i < 20; ++i) {
    const Vec2 p(5 - 0.1 * i, -2 + 0.3 * i);
    h.push_back(p);
    q.push_back(a * p);
  }
  const auto mapped = features::map_line(features::fit_line(h, 0.01), a);
  const auto direct = features::fit_line(q, 0.01);
  EXPECT_NEAR(mapped.line.rho, direct.line.rho, 1e-9);
  EXPECT_NEAR(geometry::angle_diff(mapped.line.alpha, direct.line.alpha), 0, 1e-9);
}

TEST(RangeWeightedHough, SearchWindowsOfAnySizeStayBounded) {
  // A lost pose's covariance widens the windows without limit; the search
  // must neither overflow its bin counts nor allocate for them.
  world::World w = empty_world();
  w.buildings = {box("n", -8, 6, 12, 6.5)};
  const Drive d = drive(w, 1);
  std::vector<int> valid;
  for (int b = 0; b < d.points.size(); ++b)
    if (d.points.beams[static_cast<std::size_t>(b)].valid) valid.push_back(b);
  ASSERT_GT(valid.size(), 10u);
  features::RangeWeightedHough hough;
  const Line expected = Line::normalized(5.0, geometry::kPi / 2);
  const auto huge = hough.strongest_near(d.points, valid, expected, 1e12, 1e12);
  ASSERT_TRUE(huge);  // the wall is still found: the window is everything
  const auto fitting = hough.strongest_near(d.points, valid, expected, 0.2, 1.0);
  ASSERT_TRUE(fitting);
  EXPECT_NEAR(huge->line.rho, fitting->line.rho, 0.2);
  EXPECT_FALSE(hough.strongest_near(d.points, valid, Line::normalized(1e9, 0), 0.1, 1.0));  // beyond rho_max
}

TEST(WallExtractor, FindsEveryWallOfARoomOneNewWallPerScan) {
  world::World w = empty_world();
  // Four walls around the robot (as four long thin buildings).
  w.buildings = {box("n", -8, 6, 12, 6.5), box("s", -8, -6.5, 12, -6), box("e", 12, -6, 12.5, 6), box("w", -8.5, -6, -8, 6)};
  const Drive first = drive(w, 1);
  EXPECT_EQ(first.walls.size(), 1u);  // one new wall per scan
  const Drive d = drive(w, 12);
  const geometry::Pose2 pose{0.5 * 0.2 * 12 * 0.95, 0, 0};  // about where it stopped
  int found = 0;
  for (const auto& seg : {std::pair<Vec2, Vec2>{{-8, 6}, {12, 6}}, {{12, -6}, {12, 6}}, {{-8, -6}, {12, -6}}})
    found += find(d.walls, truth_line(pose, seg.first, seg.second)) != nullptr;
  EXPECT_EQ(found, 3);  // north, east and south (west is behind the laser)
  for (const auto& wall : d.walls) {
    EXPECT_LT(wall.residual_std, 0.02);
    EXPECT_LT(wall.cov[0], 1e-3);
  }
  int offered = 0;
  for (const auto& wall : d.walls) offered += wall.is_new_wall;
  EXPECT_GE(offered, 2);  // tracked for three scans while moving: offered to the filter
}

TEST(WallEndpoints, CornerOfABuildingIsSharedByBothWalls) {
  world::World w = empty_world();
  w.start = {0, 0, geometry::deg2rad(30)};
  w.buildings = {box("b", 8, 4, 18, 12)};  // its south-west corner (8, 4) faces the robot
  const Drive d = drive(w, 10, 0.3);
  ASSERT_GE(d.walls.size(), 2u);
  int corners = 0;
  for (const auto& wall : d.walls)
    for (int e = 0; e < 2; ++e)
      if (wall.end_kind[e] == core::msgs::wall_observation_t::END_CORNER) {
        ++corners;
        EXPECT_GE(wall.corner_with[e], 0);
        EXPECT_TRUE(wall.end_real[e]);
        EXPECT_GT(wall.end_var[e], 0);
      }
  EXPECT_EQ(corners, 2);  // the same corner, on each of the two walls
}

TEST(WallEndpoints, CollinearWallsWithAGapStayTwoWallsWithFreeEnds) {
  world::World w = empty_world();
  w.start = {0, 0, geometry::deg2rad(90)};
  // Two walls on x = 6 with a 2 m gap between y = 5 and y = 7 ahead of the
  // robot; through the gap, far away, another wall.
  w.buildings = {box("a", 6, -8, 6.4, 5), box("b", 6, 7, 6.4, 20), box("far", 30, -20, 31, 40)};
  const Drive d = drive(w, 12, 0.2);
  const auto* a = find(d.walls, truth_line({0, 0.2 * 0.2 * 12 * 0.9, geometry::deg2rad(90)}, {6, -8}, {6, 12}));
  ASSERT_TRUE(a);
  int on_line = 0, free_ends = 0;
  for (const auto& wall : d.walls) {
    if (std::abs(wall.rho - a->rho) > 0.1 || std::abs(geometry::angle_diff(wall.alpha, a->alpha)) > 0.03) continue;
    ++on_line;
    // Never bridging the gap: world y in (5, 7), the laser about 0.8 m north of the start.
    const double gap_middle = 6.0 - 0.8;
    EXPECT_FALSE(std::min(wall.x0, wall.x1) < gap_middle && std::max(wall.x0, wall.x1) > gap_middle);
    for (int e = 0; e < 2; ++e) free_ends += wall.end_kind[e] == core::msgs::wall_observation_t::END_FREE;
  }
  EXPECT_EQ(on_line, 2);
  EXPECT_GE(free_ends, 2);  // both sides of the gap show the far wall behind
}

TEST(WallExtractor, SeeThroughFenceIsNeverOfferedTheWallBehindIs) {
  world::World w = empty_world();
  // A see-through fence ahead, and a wall behind it reaching well beyond it.
  w.fences.push_back({{{5, -3}, {5, 3}}, 2.0, 0.5});
  w.buildings = {box("behind", 9, -15, 9.5, 15)};
  // The ray caster draws see-through from its own seed; drive and collect.
  sim::Simulation s(w, core::RobotModel(), {}, 4);
  features::WallExtractor extractor;
  sim::SensorSink sink;
  std::vector<core::msgs::laser_scan_t> scans;
  sink.scan = [&](const core::msgs::laser_scan_t& m) { scans.push_back(m); };
  s.set_command(0.3, 0.0);
  while (scans.size() < 15) s.step(sink);
  geometry::Pose2 last;
  bool fence_offered = false, wall_offered = false;
  for (const auto& scan : scans) {
    const auto points = features::ScanPoints::from_scan(scan, 0, 0);
    for (const auto& f : extractor.extract(points, {0.3 * 0.2, 0, 0}, {0.35, 0}, nullptr)) {
      const auto m = features::to_message(f);
      if (!m.is_new_wall) continue;
      const double x = m.rho;  // both are ahead, normal along the heading
      (x < 7 ? fence_offered : wall_offered) = true;
    }
  }
  EXPECT_FALSE(fence_offered);
  EXPECT_TRUE(wall_offered);
}

TEST(WallExtractor, GroundSeenOnATwentyDegreeDownslopeIsNotAWall) {
  // The robot drives down a 20-degree ramp towards flat ground: its tilted
  // scan plane meets the flat ground ahead in a line that moves with it.
  world::World w = empty_world();
  w.start = {-8, 0, 0};
  world::TerrainFeature ramp;
  ramp.kind = world::TerrainFeature::Kind::Ramp;
  ramp.from = {-12, 0};
  ramp.to = {0, 0};
  ramp.rise = -12 * std::tan(geometry::deg2rad(20));
  ramp.edge = 0.5;
  w.terrain.push_back(ramp);
  const Drive d = drive(w, 15, 0.4);
  int offered = 0, seen = 0;
  for (const auto& wall : d.walls) {
    ++seen;
    offered += wall.is_new_wall;
  }
  EXPECT_GT(std::abs(sim::Simulation(w, core::RobotModel(), {}, 1).base().attitude.pitch), geometry::deg2rad(15));
  EXPECT_EQ(offered, 0) << seen << " lines seen";
}

TEST(WallExtractor, EmptyAndInvalidScansGiveNoWalls) {
  features::WallExtractor extractor;
  core::msgs::laser_scan_t scan{};
  scan.angle_min = -1.57f;
  scan.angle_increment = 0.01745f;
  scan.range_max = 40;
  scan.ranges.assign(181, NAN);
  scan.nranges = 181;
  const auto nan_points = features::ScanPoints::from_scan(scan, 0, 0);
  EXPECT_EQ(nan_points.valid_count, 0);
  EXPECT_EQ(nan_points.invalid_count, 181);
  EXPECT_TRUE(extractor.extract(nan_points, {}, {0.35, 0}, nullptr).empty());
  scan.ranges.assign(181, INFINITY);
  EXPECT_TRUE(extractor.extract(features::ScanPoints::from_scan(scan, 0, 0), {}, {0.35, 0}, nullptr).empty());
  scan.ranges.clear();
  scan.nranges = 0;
  EXPECT_TRUE(extractor.extract(features::ScanPoints::from_scan(scan, 0, 0), {}, {0.35, 0}, nullptr).empty());
}

TEST(WallExtractor, BeamsThatReadNothingDoNotCutAFarWall) {
  world::World w = empty_world();
  // A facade 18 m to the left, seen out to 35 m: there two beams span more
  // than the largest gap inside a wall, so a NaN beam would cut it.
  w.buildings = {box("far", -5, 18, 30, 18.5)};
  const auto length = [&](int nan_every) {
    const Drive d = drive(w, 6, 0.3, 0.0, nan_every);
    double longest = 0;
    for (const auto& wall : d.walls) longest = std::max(longest, std::hypot(wall.x1 - wall.x0, wall.y1 - wall.y0));
    return longest;
  };
  const double clean = length(0);
  ASSERT_GT(clean, 15.0);
  EXPECT_GT(length(4), 0.9 * clean);  // a quarter of the beams NaN
}
