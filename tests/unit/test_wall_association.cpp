// The wall SLAM's association rules that keep one bad observation (or a
// lost pose) from moving the map: plausibility bounds, ambiguity, joint
// compatibility, and the support an uncertain pose needs.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "ekf_backend.hpp"
#include "wall_scenes.hpp"
#include "wall_slam.hpp"

using namespace wallslam;
using namespace wallslam::filters;
namespace msgs = core::msgs;

namespace {

using wall_scenes::observe;
using wall_scenes::scan;
using wall_scenes::stay;
using Vec = Eigen::Vector2d;

const Eigen::Vector3d kOrigin(0, 0, 0);
// A wall 5 m ahead (across x) and one 4 m to the left (along x).
const Vec kAhead0(5, -3), kAhead1(5, 3), kLeft0(-2, 4), kLeft1(4, 4);

// A map of two walls (world segments), seen from a well-known origin.
WallSlam map_of(const std::array<Vec, 4>& walls, WallSlamOptions o = {}) {
  WallSlam slam(std::make_unique<EkfBackend>(), o);
  slam.start(kOrigin, 1e-6 * Eigen::Matrix3d::Identity());
  slam.observe_walls(scan(1000000, {observe(kOrigin, walls[0], walls[1], -1, true),
                                    observe(kOrigin, walls[2], walls[3], -1, true)}));
  EXPECT_EQ(slam.walls().size(), 2u);
  return slam;
}

// The wall ahead and the wall to the left.
WallSlam mapped(WallSlamOptions o = {}) { return map_of({kAhead0, kAhead1, kLeft0, kLeft1}, o); }

WallSlamOptions no_relocalising() {
  WallSlamOptions o;
  o.relocalise_sigma = 10;
  return o;
}

}  // namespace

TEST(WallAssociation, AWallFarOffItsPredictionIsNoMatchWhateverTheCovariance) {
  WallSlam slam = mapped();
  slam.predict(stay(1200000, 0.3, 1.0));  // heading sigma 57 deg: everything fits the gate
  // The wall ahead, seen 40 deg turned.
  const Eigen::Vector3d turned(0, 0, 0.7);
  slam.observe_walls(scan(1200000, {observe(turned, kAhead0, kAhead1, 0, false)}));
  EXPECT_EQ(slam.stats().wall_updates, 0);
  EXPECT_EQ(slam.stats().gate_rejections, 1);
  // The same with the bound lifted is taken.
  WallSlamOptions loose;
  loose.max_innovation_deg = 90;
  WallSlam trusting = mapped(loose);
  trusting.predict(stay(1200000, 0.3, 1.0));
  trusting.observe_walls(scan(1200000, {observe(turned, kAhead0, kAhead1, 0, false)}));
  EXPECT_EQ(trusting.stats().wall_updates, 1);
}

TEST(WallAssociation, TwoMapWallsInsideTheGateAreAnAmbiguity) {
  // Two parallel walls 0.4 m apart ahead.
  WallSlam slam = map_of({Vec(5, -3), Vec(5, 3), Vec(5.4, 3.5), Vec(5.4, 9)}, no_relocalising());
  slam.predict(stay(1200000, 0.5, 0.01));
  // A wall between them, overlapping both, that nobody proposed.
  slam.observe_walls(scan(1200000, {observe(kOrigin, {5.2, 1}, {5.2, 6}, -1, false)}));
  EXPECT_EQ(slam.stats().ambiguous, 1);
  EXPECT_EQ(slam.stats().wall_updates, 0);
}

TEST(WallAssociation, JointlyIncompatibleAssociationsAreNotAllUsed) {
  // Two parallel walls across x, ahead and behind.
  const std::array<Vec, 4> across{Vec(5, -3), Vec(5, 3), Vec(-5, -3), Vec(-5, 3)};
  WallSlam slam = map_of(across, no_relocalising());
  slam.predict(stay(1200000, 0.3, 1e-4));
  // Each alone fits (the robot 0.6 m forward, or 0.6 m back: 2 sigma),
  // together they cannot: one pose does not explain both.
  auto ahead = observe(Eigen::Vector3d(0.6, 0, 0), {5, -3}, {5, 3}, 0, false);
  auto behind = observe(Eigen::Vector3d(-0.6, 0, 0), {-5, -3}, {-5, 3}, 1, false);
  slam.observe_walls(scan(1200000, {ahead, behind}));
  EXPECT_GE(slam.stats().joint_rejections, 1);
  EXPECT_EQ(slam.stats().wall_updates, 1);

  // Without the joint test the first is applied and the second, gated
  // again against the state it would be applied to, no longer fits.
  WallSlamOptions off = no_relocalising();
  off.joint_compatibility = false;
  WallSlam naive = map_of(across, off);
  naive.predict(stay(1200000, 0.3, 1e-4));
  naive.observe_walls(scan(1200000, {ahead, behind}));
  EXPECT_EQ(naive.stats().joint_rejections, 0);
  EXPECT_EQ(naive.stats().regate_rejections, 1);
  EXPECT_EQ(naive.stats().wall_updates, 1);
}

TEST(WallAssociation, AnUncertainPoseUsesOnlyWallsThatPinItTogether) {
  WallSlam slam = mapped();
  slam.predict(stay(1200000, 2.0, 0.01));  // position sigma 2.8 m > relocalise_sigma
  ASSERT_TRUE(slam.relocalising());
  // One wall alone: not used, nor is a new one started.
  slam.observe_walls(scan(1200000, {observe(kOrigin, kAhead0, kAhead1, 0, false),
                                    observe(kOrigin, {-6, -2}, {-6, 2}, -1, true)}));
  EXPECT_EQ(slam.stats().wall_updates, 0);
  EXPECT_EQ(slam.stats().unsupported_scans, 1);
  EXPECT_EQ(slam.stats().walls_held_back, 1);
  EXPECT_EQ(slam.walls().size(), 2u);
  // Both walls, at right angles: the pose is found again.
  slam.predict(stay(1400000, 0, 0));
  slam.observe_walls(scan(1400000, {observe(kOrigin, kAhead0, kAhead1, 0, false),
                                    observe(kOrigin, kLeft0, kLeft1, 1, false)}));
  EXPECT_EQ(slam.stats().wall_updates, 2);
  EXPECT_FALSE(slam.relocalising());
}

TEST(WallAssociation, WhereNothingPinsTheUncertainPoseMappingGoesOnAfterThePatience) {
  WallSlamOptions o;
  o.relocalise_patience_s = 10;
  WallSlam slam = mapped(o);
  slam.predict(stay(1200000, 2.0, 0.01));  // position sigma 2.8 m > relocalise_sigma
  // New ground: walls nobody mapped, one each scan, a second apart.
  int64_t t = 1200000;
  const auto new_wall = [&](double x) {
    slam.observe_walls(scan(t, {observe(kOrigin, {x, -2}, {x, 2}, -1, true)}));
    t += 1000000;
    slam.predict(stay(t, 0, 0));
  };
  for (int k = 0; k < 10; ++k) new_wall(-6 - k);
  EXPECT_EQ(slam.walls().size(), 2u) << "held back while the patience lasts";
  EXPECT_TRUE(slam.relocalising());
  new_wall(-17);
  new_wall(-18);
  EXPECT_FALSE(slam.relocalising());
  EXPECT_EQ(slam.stats().relocalise_given_up, 1);
  EXPECT_EQ(slam.walls().size(), 3u) << "the first wall past the patience is mapped";
  EXPECT_GT(slam.position_sigma(), o.relocalise_sigma);
  // With no patience the guard holds for good.
  o.relocalise_patience_s = 0;
  WallSlam strict = mapped(o);
  strict.predict(stay(1200000, 2.0, 0.01));
  for (int k = 0; k < 30; ++k)
    strict.observe_walls(scan(1200000 + k * 1000000, {observe(kOrigin, {-6.0 - k, -2}, {-6.0 - k, 2}, -1, true)}));
  EXPECT_EQ(strict.walls().size(), 2u);
  EXPECT_TRUE(strict.relocalising());
}

TEST(WallAssociation, AnOpenEndGrowsOnlyToWhatIsSeenContinuingTheWall) {
  const auto far_end = [](const WallSlam& slam) {
    const MapWall& w = slam.walls()[0];
    return std::max(slam.backend().point(w.p[0]).y(), slam.backend().point(w.p[1]).y());
  };
  WallSlam slam = mapped(no_relocalising());
  ASSERT_NEAR(far_end(slam), 3.0, 1e-6);
  // The same line 1 m past the end (across a door): another wall in line.
  slam.predict(stay(1200000, 0.01, 0.001));
  slam.observe_walls(scan(1200000, {observe(kOrigin, {5, 4}, {5, 6}, 0, false)}));
  EXPECT_EQ(slam.stats().wall_updates, 1);
  EXPECT_EQ(slam.stats().extended_ends, 0);
  EXPECT_NEAR(far_end(slam), 3.0, 0.05);
  // Seen continuing from inside the wall: the end moves out to what was seen.
  slam.predict(stay(1400000, 0.01, 0.001));
  slam.observe_walls(scan(1400000, {observe(kOrigin, {5, 2}, {5, 6}, 0, false)}));
  EXPECT_EQ(slam.stats().extended_ends, 1);
  EXPECT_NEAR(far_end(slam), 6.0, 0.05);
}

TEST(WallAssociation, TwoPiecesOfAWallAreOneObservationOfIt) {
  // The wall ahead seen on both sides of a door: y in [-3, -0.5] and [0.5, 3].
  const auto pieces = [](int64_t t) {
    return scan(t, {observe(kOrigin, {5, -3}, {5, -0.5}, 0, false), observe(kOrigin, {5, 0.5}, {5, 3}, -1, true)});
  };
  WallSlam slam = mapped(no_relocalising());
  const Eigen::Matrix3d before = slam.backend().pose_cov();
  slam.predict(stay(1200000, 0.01, 0.001));
  slam.observe_walls(pieces(1200000));
  EXPECT_EQ(slam.stats().fused_pieces, 1);
  EXPECT_EQ(slam.stats().wall_updates, 1);  // one observation per wall
  EXPECT_EQ(slam.walls().size(), 2u);       // and no second wall on its line
  EXPECT_LT(slam.backend().pose_cov()(0, 0), before(0, 0) + 1e-4);

  // Without fusing, the second piece starts a wall on the same line, or is lost.
  WallSlamOptions apart = no_relocalising();
  apart.fuse_pieces = false;
  WallSlam split = mapped(apart);
  split.predict(stay(1200000, 0.01, 0.001));
  split.observe_walls(pieces(1200000));
  EXPECT_EQ(split.stats().fused_pieces, 0);
  EXPECT_EQ(split.walls().size(), 3u);

  // The fused observation carries both pieces' information: the pose's
  // distance to the wall is better known than from either piece alone.
  WallSlam one = mapped(no_relocalising());
  one.predict(stay(1200000, 0.01, 0.001));
  one.observe_walls(scan(1200000, {observe(kOrigin, {5, -3}, {5, -0.5}, 0, false)}));
  EXPECT_LT(slam.backend().pose_cov()(0, 0), one.backend().pose_cov()(0, 0));
}

TEST(WallAssociation, ScansWhoseProposedWallsAllFailSayTheFilterLostTrack) {
  // The robot is `off` from where its odometry says it stayed, and sure of it.
  auto drive = [&](WallSlam& slam, const Eigen::Vector3d& off, int scans) {
    for (int k = 1; k <= scans; ++k) {
      const int64_t t = 1000000 + 200000 * k;
      slam.predict(stay(t, 1e-4, 1e-5));
      slam.observe_walls(scan(t, {observe(off, kAhead0, kAhead1, 0, false), observe(off, kLeft0, kLeft1, 1, false)}));
    }
  };
  // 1.4 m off: after ten such scans the pose is doubted by half a metre and
  // must be found as a lost one is, by two walls at an angle; the next
  // scan's walls fit and put it back.
  const Eigen::Vector3d near(-1, -1, 0);
  WallSlam slam = mapped();
  drive(slam, near, 9);
  EXPECT_EQ(slam.stats().divergences, 0);
  EXPECT_FALSE(slam.relocalising());
  drive(slam, near, 1);
  EXPECT_EQ(slam.stats().divergences, 1);
  EXPECT_GE(slam.position_sigma(), slam.options().diverged_position_sigma);
  EXPECT_LT(slam.position_sigma(), slam.options().relocalise_sigma);
  EXPECT_TRUE(slam.relocalising());
  drive(slam, near, 1);
  EXPECT_FALSE(slam.relocalising());
  EXPECT_NEAR(slam.backend().pose().x(), near.x(), 0.05);
  EXPECT_NEAR(slam.backend().pose().y(), near.y(), 0.05);
  EXPECT_LT(slam.position_sigma(), 0.1);
  drive(slam, near, 30);
  EXPECT_EQ(slam.stats().divergences, 1);

  // Further off than half a metre of doubt reaches: doubted twice as much
  // each ten scans, up to relocalise_sigma, where the guard holds new walls
  // back until two walls at an angle pin the pose.
  const Eigen::Vector3d far(-3, -3, 0);
  WallSlam lost = mapped();
  drive(lost, far, 10);
  EXPECT_EQ(lost.stats().divergences, 1);
  EXPECT_LT(lost.position_sigma(), lost.options().relocalise_sigma);
  drive(lost, far, 10);
  EXPECT_EQ(lost.stats().divergences, 2);
  EXPECT_GE(lost.position_sigma(), lost.options().relocalise_sigma);
  EXPECT_TRUE(lost.relocalising());

  WallSlamOptions off;
  off.diverged_scans = 0;
  WallSlam unjudged = mapped(off);
  drive(unjudged, near, 20);
  EXPECT_EQ(unjudged.stats().divergences, 0);
  EXPECT_LT(unjudged.position_sigma(), 0.1);
}

TEST(WallAssociation, AWallSeenThroughIsJudgedBadAndADoorwayIsNot) {
  // A wall 4 m behind the one ahead, seen through it: the one ahead is not there.
  const Vec behind0(9, -3), behind1(9, 3);
  WallSlam slam = mapped();
  for (int k = 1; k <= 5; ++k) {
    const int64_t t = 1000000 + 200000 * k;
    slam.predict(stay(t, 1e-3, 1e-4));
    EXPECT_TRUE(slam.bad_walls().empty()) << "scan " << k;
    // The wall to the left is seen too: the pose agrees with the map.
    slam.observe_walls(
        scan(t, {observe(kOrigin, behind0, behind1, -1, true), observe(kOrigin, kLeft0, kLeft1, 1, false)}));
  }
  EXPECT_EQ(slam.bad_walls(), std::vector<int>{0});
  slam.remove_wall(0);
  EXPECT_TRUE(slam.bad_walls().empty());
  // The same wall seen again is not used.
  const int64_t before = slam.stats().wall_updates;
  slam.predict(stay(2400000, 1e-3, 1e-4));
  slam.observe_walls(scan(2400000, {observe(kOrigin, kAhead0, kAhead1, 0, false)}));
  EXPECT_EQ(slam.stats().wall_updates, before);
  EXPECT_EQ(slam.stats().removed_observations, 1);

  // Through a doorway's width only (0.8 m of the room behind): no judgement.
  WallSlam doorway = mapped();
  for (int k = 1; k <= 20; ++k) {
    const int64_t t = 1000000 + 200000 * k;
    doorway.predict(stay(t, 1e-3, 1e-4));
    doorway.observe_walls(
        scan(t, {observe(kOrigin, Vec(9, -0.4), Vec(9, 0.4), -1, false), observe(kOrigin, kLeft0, kLeft1, 1, false)}));
  }
  EXPECT_GE(doorway.stats().wall_updates, 20);
  EXPECT_TRUE(doorway.bad_walls().empty());
  EXPECT_EQ(doorway.stats().seen_through, 0);
}

TEST(WallAssociation, AWallSeenALittleOffAtAGrazingAngleIsNotSeenThrough) {
  // A long wall to the left along the heading, seen far ahead 0.3 m beyond
  // its line (the pose a little off; not matched): at 7-15 degrees the rays
  // end 1-2 m past the wall along them, but only 0.3 m behind it.
  const Vec side0(0, 2), side1(20, 2);
  const auto drive = [&](WallSlam& slam, const Vec& seen0, const Vec& seen1) {
    for (int k = 1; k <= 10; ++k) {
      const int64_t t = 1000000 + 200000 * k;
      slam.predict(stay(t, 1e-3, 1e-4));
      slam.observe_walls(
          scan(t, {observe(kOrigin, seen0, seen1, -1, false), observe(kOrigin, kAhead0, kAhead1, 0, false)}));
    }
  };
  WallSlam grazed = map_of({kAhead0, kAhead1, side0, side1});
  drive(grazed, Vec(10, 2.3), Vec(20, 2.3));
  EXPECT_EQ(grazed.stats().seen_through, 0);
  EXPECT_TRUE(grazed.bad_walls().empty());
  // Well behind it (a room 3 m beyond), the same rays do see through it.
  WallSlam through = map_of({kAhead0, kAhead1, side0, side1});
  drive(through, Vec(10, 5), Vec(20, 5));
  EXPECT_GT(through.stats().seen_through, 0);
}

TEST(WallAssociation, AScanWhoseTiltIsUnknownUpdatesTheMapButAddsNoWall) {
  // The IMU is out: the tilt the motion carries is the last one measured,
  // and a line may be the ground seen on a slope.
  auto out_of_tilt = [](int64_t utime) {
    msgs::motion_t m = stay(utime, 0.01, 0.001);
    m.flags |= msgs::motion_t::FLAG_IMU_OUTAGE;
    return m;
  };
  const Vec far0(-6, -8), far1(6, -8);  // a new wall 8 m to the right
  WallSlam slam = mapped();
  slam.predict(out_of_tilt(1200000));
  EXPECT_FALSE(slam.may_map());
  slam.observe_walls(scan(1200000, {observe(kOrigin, kAhead0, kAhead1, 0, false),
                                    observe(kOrigin, far0, far1, -1, true)}));
  EXPECT_EQ(slam.stats().wall_updates, 1);
  EXPECT_EQ(slam.walls().size(), 2u);
  // Measured again, the same scan adds it.
  slam.predict(stay(1400000, 0.01, 0.001));
  EXPECT_TRUE(slam.may_map());
  slam.observe_walls(scan(1400000, {observe(kOrigin, far0, far1, -1, true)}));
  EXPECT_EQ(slam.walls().size(), 3u);
  // Unless told to map without the tilt.
  WallSlamOptions anyway;
  anyway.map_without_tilt = true;
  WallSlam trusting = mapped(anyway);
  trusting.predict(out_of_tilt(1200000));
  trusting.observe_walls(scan(1200000, {observe(kOrigin, far0, far1, -1, true)}));
  EXPECT_EQ(trusting.walls().size(), 3u);
}
