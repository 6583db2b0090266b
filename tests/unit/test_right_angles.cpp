// The right-angle prior of the wall SLAM: walls square to the building's
// axes are measured as square, which gives back the heading a turn away
// from every mapped wall would lose.

#include <gtest/gtest.h>

#include <cmath>

#include "ekf_backend.hpp"
#include "wall_scenes.hpp"
#include "wall_slam.hpp"
#include "wallslam/geometry/angles.hpp"

using namespace wallslam;
using namespace wallslam::filters;
using wall_scenes::observe;
using wall_scenes::scan;
using wall_scenes::stay;
using Vec = Eigen::Vector2d;
namespace msgs = core::msgs;

namespace {

const Eigen::Vector3d kOrigin(0, 0, 0);

// Three walls square to each other around the origin: one ahead (across
// x), two along x to the left and right.
WallSlam square_room(WallSlamOptions o = {}) {
  WallSlam slam(std::make_unique<EkfBackend>(), o);
  slam.start(kOrigin, 1e-6 * Eigen::Matrix3d::Identity());
  slam.observe_walls(scan(1000000, {observe(kOrigin, {8, -4}, {8, 4}, -1, true),
                                    observe(kOrigin, {-3, 6}, {5, 6}, -1, true),
                                    observe(kOrigin, {-3, -6}, {5, -6}, -1, true)}));
  EXPECT_EQ(slam.walls().size(), 3u);
  return slam;
}

// A quarter turn on the spot that the odometry reports 3 degrees too far.
const Eigen::Vector3d kTurned(0, 0, geometry::kPi / 2);
msgs::motion_t quarter_turn_overestimated(int64_t utime) {
  msgs::motion_t m = stay(utime, 0.01, 0.05);
  m.dtheta = geometry::kPi / 2 + geometry::deg2rad(3);
  return m;
}

double heading_error_deg(const WallSlam& slam, const Eigen::Vector3d& truth) {
  return std::abs(geometry::rad2deg(geometry::angle_diff(slam.backend().pose().z(), truth.z())));
}

// The wall behind the start, seen after the turn: square to the room's
// walls and far from each of them.
msgs::wall_observation_t wall_behind(int map_id, bool is_new) {
  return observe(kTurned, {-7, -4}, {-7, 4}, map_id, is_new);
}

}  // namespace

TEST(RightAngles, TheAxisWaitsForThreeSquareWallsSoThatADiagonalCannotSetIt) {
  WallSlam slam(std::make_unique<EkfBackend>(), WallSlamOptions{});
  slam.start(kOrigin, 1e-6 * Eigen::Matrix3d::Identity());
  // A diagonal wall first, and one wall across x.
  slam.observe_walls(scan(1000000, {observe(kOrigin, {2, -8}, {8, -2}, -1, true),
                                    observe(kOrigin, {8, -1}, {8, 6}, -1, true)}));
  slam.observe_walls(scan(1200000, {observe(kOrigin, {-3, 6}, {5, 6}, -1, true)}));
  EXPECT_EQ(slam.stats().right_angle_updates, 0) << "two square walls are no axes yet";
  slam.observe_walls(scan(1400000, {observe(kOrigin, {-4, -7}, {-1, -7}, -1, true)}));
  EXPECT_EQ(slam.walls().size(), 4u);
  // The three square walls found: the axis is one, the two others are
  // squared to it, the diagonal is left alone.
  EXPECT_EQ(slam.stats().right_angle_updates, 2);
}

TEST(RightAngles, ANewWallSquaredToTheAxisTurnsBackTheHeadingItWasPlacedFrom) {
  WallSlam slam = square_room();
  slam.predict(quarter_turn_overestimated(1200000));
  slam.observe_walls(scan(1200000, {wall_behind(-1, true)}));
  ASSERT_EQ(slam.walls().size(), 4u);
  EXPECT_EQ(slam.stats().right_angle_updates, 3);
  EXPECT_LT(heading_error_deg(slam, kTurned), 0.5);

  // Without the prior the new wall is placed from the wrong heading and
  // nothing takes the error out.
  WallSlamOptions off;
  off.right_angle_tolerance_deg = 0;
  WallSlam plain = square_room(off);
  plain.predict(quarter_turn_overestimated(1200000));
  plain.observe_walls(scan(1200000, {wall_behind(-1, true)}));
  EXPECT_EQ(plain.stats().right_angle_updates, 0);
  EXPECT_GT(heading_error_deg(plain, kTurned), 2.9);
}

TEST(RightAngles, AWallSeenButNotMappedMeasuresTheHeadingOncePerTrack) {
  WallSlam slam = square_room();
  msgs::wall_observation_t seen = wall_behind(-1, false);
  seen.track_id = 7;
  slam.predict(quarter_turn_overestimated(1200000));
  slam.observe_walls(scan(1200000, {seen}));
  EXPECT_EQ(slam.walls().size(), 3u) << "not a new wall: only a heading measurement";
  EXPECT_EQ(slam.stats().right_angle_headings, 1);
  EXPECT_LT(heading_error_deg(slam, kTurned), 0.5);

  // The same track again, after another turn that comes out 3 degrees too
  // far: its one measurement is spent (its errors would not be independent).
  slam.predict(stay(1400000, 0.01, 0.05));
  msgs::motion_t nudge = stay(1600000, 0.01, 0.05);
  nudge.dtheta = geometry::deg2rad(3);
  slam.predict(nudge);
  slam.observe_walls(scan(1600000, {seen}));
  EXPECT_EQ(slam.stats().right_angle_headings, 1);
  EXPECT_GT(heading_error_deg(slam, kTurned), 2.5);
}

TEST(RightAngles, AWallFarFromSquareIsNotMeasured) {
  WallSlam slam = square_room();
  slam.predict(stay(1200000, 0.01, 0.05));
  // 20 degrees off the axes, beyond the 5 degree tolerance.
  const double a = geometry::deg2rad(20);
  slam.observe_walls(scan(1200000, {observe(kOrigin, {-6, -2}, {-6 + 6 * std::sin(a), -2 + 6 * std::cos(a)}, -1, true)}));
  EXPECT_EQ(slam.walls().size(), 4u);
  EXPECT_EQ(slam.stats().right_angle_updates, 2);  // the room's own two, no more
  EXPECT_EQ(slam.stats().right_angle_rejections, 0);
}

namespace {

// The room, then a heading 4 degrees off that the filter is sure of (its
// sigma 0.1 degree); `flags` say where the turn came from (none: a gyro's).
constexpr int32_t kOdometryAlone = msgs::motion_t::FLAG_ODOMETRY_HEADING;
constexpr int32_t kImuOutage =
    int32_t{msgs::motion_t::FLAG_ODOMETRY_HEADING} | int32_t{msgs::motion_t::FLAG_IMU_OUTAGE};
WallSlam room_with_a_confident_heading_error(int32_t flags) {
  WallSlam slam = square_room();
  msgs::motion_t m = stay(1200000, 0.001, geometry::deg2rad(0.1));
  m.dtheta = geometry::deg2rad(4);
  m.flags |= flags;
  slam.predict(m);
  return slam;
}

// A tracked line not in the map, seen from where the robot really is.
msgs::wall_observation_t tracked(const Vec& a, const Vec& b, int track) {
  msgs::wall_observation_t o = observe(kOrigin, a, b, -1, false);
  o.track_id = track;
  return o;
}

}  // namespace

TEST(RightAngles, TwoLinesThatAgreeOnARefusedHeadingErrorMakeTheFilterDoubtIt) {
  WallSlam slam = room_with_a_confident_heading_error(kOdometryAlone);
  // Across the axes behind the robot, and along them ahead: two lines.
  slam.observe_walls(scan(1200000, {tracked({-4, -3}, {-4, 3}, 7), tracked({-2, 3.5}, {4, 3.5}, 8)}));
  // Both refused by the gate; the second, agreeing with the first, is
  // measured again once the heading is doubted.
  EXPECT_EQ(slam.stats().right_angle_rejections, 2);
  EXPECT_EQ(slam.stats().right_angle_doubts, 1);
  EXPECT_EQ(slam.stats().right_angle_headings, 1);
  EXPECT_LT(heading_error_deg(slam, kOrigin), 1.0);
}

TEST(RightAngles, OneWallSeenAsTwoTracksIsOneWitnessAndAGyrosHeadingIsNotDoubted) {
  // Two tracks of one line (a wall that is simply not square is refused
  // every time it is seen): no doubt.
  WallSlam one_wall = room_with_a_confident_heading_error(kOdometryAlone);
  one_wall.observe_walls(scan(1200000, {tracked({-4, -3.5}, {-4, 0}, 7), tracked({-4.2, 0.5}, {-4.2, 4}, 8)}));
  EXPECT_EQ(one_wall.stats().right_angle_rejections, 2);
  EXPECT_EQ(one_wall.stats().right_angle_doubts, 0);
  EXPECT_GT(heading_error_deg(one_wall, kOrigin), 3.5);
  // Two lines, but the turn came from a gyro.
  WallSlam gyro = room_with_a_confident_heading_error(0);
  gyro.observe_walls(scan(1200000, {tracked({-4, -3}, {-4, 3}, 7), tracked({-2, 3.5}, {4, 3.5}, 8)}));
  EXPECT_EQ(gyro.stats().right_angle_doubts, 0);
  EXPECT_GT(heading_error_deg(gyro, kOrigin), 3.5);
}

TEST(RightAngles, NorTheOdometrysHeadingThatBridgesAnImuOutage) {
  // The same two lines while the IMU is out: the scans' tilt is unknown,
  // so lines that agree against the heading may be bent by it.
  WallSlam slam = room_with_a_confident_heading_error(kImuOutage);
  slam.observe_walls(scan(1200000, {tracked({-4, -3}, {-4, 3}, 7), tracked({-2, 3.5}, {4, 3.5}, 8)}));
  EXPECT_EQ(slam.stats().right_angle_rejections, 2);
  EXPECT_EQ(slam.stats().right_angle_doubts, 0);
  EXPECT_GT(heading_error_deg(slam, kOrigin), 3.5);
}
