// The laser's mount from the turns in place of a log that does not state it.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "carmen_import.hpp"
#include "carmen_laser_mount.hpp"
#include "laser_mount_estimate.hpp"
#include "test_support.hpp"

namespace wallslam::filters {
namespace {

using Vec2 = Eigen::Vector2d;

constexpr double kWidth = 10, kDepth = 6;  // the room: walls at x = 0, x = kWidth, y = 0, y = kDepth

// The ranges of a 181-beam, 180-degree laser at `laser` (x, y, theta) in
// the room, with Gaussian noise.
std::vector<double> room_ranges(const Eigen::Vector3d& laser, double noise, std::mt19937& rng) {
  std::normal_distribution<double> n(0, noise);
  std::vector<double> ranges;
  for (int i = 0; i < 181; ++i) {
    const double a = laser.z() - M_PI / 2 + i * M_PI / 180;
    const Vec2 d(std::cos(a), std::sin(a));
    double t = 1e9;
    auto hit = [&](double num, double den) {
      if (std::abs(den) > 1e-9 && num / den > 0) t = std::min(t, num / den);
    };
    hit(0 - laser.x(), d.x());
    hit(kWidth - laser.x(), d.x());
    hit(0 - laser.y(), d.y());
    hit(kDepth - laser.y(), d.y());
    ranges.push_back(t + n(rng));
  }
  return ranges;
}

std::vector<Vec2> points_of(const std::vector<double>& ranges) {
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double b = -M_PI / 2 + static_cast<double>(i) * M_PI / 180;
    points.emplace_back(ranges[i] * std::cos(b), ranges[i] * std::sin(b));
  }
  return points;
}

// Where a laser mounted at `mount` (robot frame) is when the robot is at `robot`.
Eigen::Vector3d laser_at(const Eigen::Vector3d& robot, const Vec2& mount) {
  const double c = std::cos(robot.z()), s = std::sin(robot.z());
  return {robot.x() + c * mount.x() - s * mount.y(), robot.y() + s * mount.x() + c * mount.y(), robot.z()};
}

// The robot turning in place at (4, 3) in 15-degree steps, `steps` times.
std::vector<TurnPair> turns_in_place(const Vec2& mount, int steps, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<TurnPair> pairs;
  const double step = M_PI / 12;
  std::vector<Vec2> before = points_of(room_ranges(laser_at({4, 3, 0}, mount), 0.01, rng));
  for (int k = 1; k <= steps; ++k) {
    std::vector<Vec2> now = points_of(room_ranges(laser_at({4, 3, k * step}, mount), 0.01, rng));
    pairs.push_back({before, now, Eigen::Vector3d(0, 0, step)});
    before = std::move(now);
  }
  return pairs;
}

TEST(LaserMountEstimate, FindsALaserAheadOfTheTurningAxis) {
  const LaserMountEstimate e = estimate_laser_mount(turns_in_place({0.3, 0.05}, 20, 1));
  EXPECT_EQ(e.pairs, 20);
  EXPECT_GE(e.used, 15);
  EXPECT_NEAR(e.offset.x(), 0.3, 0.01);
  EXPECT_NEAR(e.offset.y(), 0.05, 0.01);
  EXPECT_LT(e.sigma.maxCoeff(), 0.01);
  EXPECT_TRUE(e.significant);
}

TEST(LaserMountEstimate, LeavesALaserOnTheAxisThere) {
  const LaserMountEstimate e = estimate_laser_mount(turns_in_place({0, 0}, 20, 2));
  EXPECT_LT(e.offset.norm(), 0.02);
  EXPECT_FALSE(e.significant);
}

TEST(LaserMountEstimate, NeedsEnoughTurns) {
  LaserMountOptions options;
  options.min_pairs = 5;
  const LaserMountEstimate e = estimate_laser_mount(turns_in_place({0.3, 0}, 3, 3), options);
  EXPECT_EQ(e.pairs, 3);
  EXPECT_FALSE(e.significant);
}

TEST(LaserMountEstimate, TakesOnlyTurnsInPlace) {
  EXPECT_TRUE(is_turn_in_place({0.01, 0, 0.3}));
  EXPECT_FALSE(is_turn_in_place({0.2, 0, 0.3}));   // driving while turning
  EXPECT_FALSE(is_turn_in_place({0, 0, 0.02}));    // barely a turn
  EXPECT_FALSE(is_turn_in_place({0, 0, 1.5}));     // too far for the scans to overlap
}

// A DP-SLAM log (which never states the mount) of the robot turning in place,
// its laser `mount` ahead of the axis.
std::string dpslam_turns(double mount) {
  std::mt19937 rng(4);
  std::ostringstream log;
  for (int k = 0; k <= 24; ++k) {
    const Eigen::Vector3d robot(4, 3, k * M_PI / 12);
    log << "Odometry " << robot.x() << " " << robot.y() << " " << robot.z() << "\nLaser 181";
    for (double r : room_ranges(laser_at(robot, {mount, 0}), 0.01, rng)) log << " " << r;
    log << "\n";
  }
  return log.str();
}

TEST(CarmenLaserMount, PlacesTheLaserOfALogThatDoesNotSay) {
  test::TempDir dir("carmen_laser_mount");
  test::write_file(dir / "turns.log", dpslam_turns(0.3));
  carmen::Timeline t = carmen::import_log(dir / "turns.log", {});
  const UnstatedMount m = place_unstated_laser(t);
  EXPECT_EQ(m.scans, 25);
  EXPECT_EQ(m.turns, 24);
  ASSERT_TRUE(m.applied);
  EXPECT_NEAR(m.estimate.offset.x(), 0.3, 0.01);
  for (const auto& e : t.events)
    if (const auto* s = std::get_if<core::msgs::laser_scan_t>(&e.message)) EXPECT_DOUBLE_EQ(s->sensor_pose[0], m.estimate.offset.x());
  EXPECT_NE(describe(m).find("used"), std::string::npos);
}

TEST(CarmenLaserMount, KeepsTheMountALogOrTheUserStates) {
  test::TempDir dir("carmen_laser_mount_stated");
  test::write_file(dir / "turns.log", dpslam_turns(0.3));
  carmen::ImportSettings settings;
  settings.read.laser_x = 0.25;  // as --laser-mount 0.25,0,0
  carmen::Timeline t = carmen::import_log(dir / "turns.log", settings);
  const UnstatedMount m = place_unstated_laser(t);
  EXPECT_EQ(m.scans, 0);
  EXPECT_FALSE(m.applied);
  for (const auto& e : t.events)
    if (const auto* s = std::get_if<core::msgs::laser_scan_t>(&e.message)) EXPECT_DOUBLE_EQ(s->sensor_pose[0], 0.25);
}

TEST(CarmenLaserMount, KeepsTheMountOfACarmenLogWithItsParameters) {
  std::mt19937 rng(5);
  std::ostringstream log;
  log << "PARAM robot_frontlaser_offset 0.0 nohost 0\n";
  for (int k = 0; k <= 24; ++k) {
    const Eigen::Vector3d robot(4, 3, k * M_PI / 12);
    log << "FLASER 181";
    for (double r : room_ranges(laser_at(robot, {0.3, 0}), 0.01, rng)) log << " " << r;
    for (int twice = 0; twice < 2; ++twice) log << " " << robot.x() << " " << robot.y() << " " << robot.z();
    log << " " << k * 0.2 << " nohost " << k * 0.2 << "\n";
  }
  test::TempDir dir("carmen_laser_mount_params");
  test::write_file(dir / "turns.log", log.str());
  carmen::Timeline t = carmen::import_log(dir / "turns.log", {});
  EXPECT_EQ(place_unstated_laser(t).scans, 0);
}

}  // namespace
}  // namespace wallslam::filters
