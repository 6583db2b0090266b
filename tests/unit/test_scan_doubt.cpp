// The scan doubt of the wall SLAM: map walls that all refuse the pose by
// what one small pose correction explains grow the pose's covariance,
// instead of failing scan after scan until the lost-track guard fires.

#include <gtest/gtest.h>

#include "ekf_backend.hpp"
#include "wall_scenes.hpp"
#include "wall_slam.hpp"

namespace wallslam::filters {
namespace {

using wall_scenes::observe;
using wall_scenes::scan;
using wall_scenes::stay;
namespace msgs = core::msgs;

const Eigen::Vector3d kStart(0, 0, 0);

// A corridor's end: the wall ahead (across x at 6 m) and the two sides
// (along x at 1.5 m to the left and right), mapped from the start.
WallSlam corridor_end(bool doubt = true) {
  WallSlamOptions o;
  o.scan_doubt_max_m = doubt ? 0.15 : 0.0;
  o.scan_doubt_max_deg = 4;
  WallSlam slam(std::make_unique<EkfBackend>(), o);
  slam.start(kStart, 1e-6 * Eigen::Matrix3d::Identity());
  slam.observe_walls(scan(1000000, {observe(kStart, {6, -1.5}, {6, 1.5}, -1, true),
                                    observe(kStart, {-2, 1.5}, {5, 1.5}, -1, true),
                                    observe(kStart, {-2, -1.5}, {5, -1.5}, -1, true)}));
  EXPECT_EQ(slam.walls().size(), 3u);
  return slam;
}

// A turn on the spot of 0.2 rad that moved the robot 10 cm to its left and
// 10 cm back (a laser off the turning axis), which the motion's covariance
// (1 cm, 0.1 degree) does not allow for; `flags` say where the turn came
// from (none: a gyro's).
const Eigen::Vector3d kAfterTurn(-0.10, 0.10, 0.2);
constexpr int32_t kOdometryAlone = msgs::motion_t::FLAG_ODOMETRY_HEADING;
constexpr int32_t kImuOutage =
    int32_t{msgs::motion_t::FLAG_ODOMETRY_HEADING} | int32_t{msgs::motion_t::FLAG_IMU_OUTAGE};
void turn_with_an_unmodelled_shift(WallSlam& slam, int32_t flags) {
  msgs::motion_t m = stay(1200000, 0.01, 0.0017);
  m.dtheta = kAfterTurn.z();
  m.flags |= flags;
  slam.predict(m);
}

// The three walls seen from the pose after the turn.
msgs::wall_observations_t corridor_seen_from(const Eigen::Vector3d& pose) {
  return scan(1200000, {observe(pose, {6, -1.5}, {6, 1.5}, 0, false), observe(pose, {-2, 1.5}, {5, 1.5}, 1, false),
                        observe(pose, {-2, -1.5}, {5, -1.5}, 2, false)});
}

// The corridor's end, the turn (its source in `flags`), then the three walls
// seen from where the robot really is; `doubt`: whether the scan doubt is on.
WallSlam corridor_seen_after_the_turn(int32_t flags, bool doubt = true) {
  WallSlam slam = corridor_end(doubt);
  turn_with_an_unmodelled_shift(slam, flags);
  slam.observe_walls(corridor_seen_from(kAfterTurn));
  return slam;
}

double position_error(const WallSlam& slam, const Eigen::Vector3d& truth) {
  return (slam.backend().pose().head<2>() - truth.head<2>()).norm();
}

TEST(ScanDoubt, WallsThatAllRefuseOneSmallShiftGrowThePosesCovarianceAndThenFit) {
  const WallSlam slam = corridor_seen_after_the_turn(kOdometryAlone);
  EXPECT_EQ(slam.stats().scan_doubts, 1);
  EXPECT_EQ(slam.stats().wall_updates, 3);
  EXPECT_LT(position_error(slam, kAfterTurn), 0.02);
}

TEST(ScanDoubt, WithoutItTheWallsAreRefused) {
  const WallSlam slam = corridor_seen_after_the_turn(kOdometryAlone, false);
  EXPECT_EQ(slam.stats().scan_doubts, 0);
  EXPECT_EQ(slam.stats().wall_updates, 0);
  EXPECT_GT(position_error(slam, kAfterTurn), 0.07);
}

TEST(ScanDoubt, AGyrosTurnIsNotDoubted) {
  const WallSlam slam = corridor_seen_after_the_turn(0);
  EXPECT_EQ(slam.stats().scan_doubts, 0);
}

TEST(ScanDoubt, NorTheOdometrysTurnThatBridgesAnImuOutage) {
  // In an outage the scans' tilt is unknown: walls that refuse the pose
  // are as likely lines the unknown tilt bent.
  const WallSlam slam = corridor_seen_after_the_turn(kImuOutage);
  EXPECT_EQ(slam.stats().scan_doubts, 0);
  EXPECT_EQ(slam.stats().wall_updates, 0);
}

TEST(ScanDoubt, WallsNoOnePoseExplainsAreNotTakenForThePosesError) {
  WallSlam slam = corridor_end();
  turn_with_an_unmodelled_shift(slam, kOdometryAlone);
  // The right side seen 20 cm nearer than it is: both sides of the
  // corridor then refuse the pose as 10 cm too far from them, which no
  // shift makes (every wall still refused, as in the first test).
  msgs::wall_observations_t s = corridor_seen_from(kAfterTurn);
  s.walls[2].rho -= 0.20;
  slam.observe_walls(s);
  EXPECT_EQ(slam.stats().scan_doubts, 0);
  EXPECT_EQ(slam.stats().wall_updates, 0);
}

TEST(ScanDoubt, AShiftBeyondTheBoundIsLeftToTheLostTrackGuard) {
  WallSlam slam = corridor_end();
  turn_with_an_unmodelled_shift(slam, kOdometryAlone);
  slam.observe_walls(corridor_seen_from(Eigen::Vector3d(-0.10, 0.4, 0.2)));  // 40 cm to the left: over 15 cm
  EXPECT_EQ(slam.stats().scan_doubts, 0);
}

}  // namespace
}  // namespace wallslam::filters
