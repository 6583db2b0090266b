#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "wallslam/eval/trajectory.hpp"

using namespace wallslam;
using wallslam::test::TempDir;

namespace {

// A path along a quarter circle, a pose every 0.5 s.
std::vector<core::io::StampedPose> arc() {
  std::vector<core::io::StampedPose> out;
  for (int k = 0; k <= 20; ++k) {
    const double a = 0.05 * k;
    out.push_back(core::io::StampedPose::from_euler(10 + 0.5 * k, 5 * std::sin(a), 5 - 5 * std::cos(a), 0, a, 0, 0));
  }
  return out;
}

std::string relation_line(const core::io::StampedPose& from, const core::io::StampedPose& to, bool backwards) {
  const geometry::Pose2 d = eval::to_pose2(to).relative_to(eval::to_pose2(from));
  const geometry::Pose2 written = backwards ? d.inverse() : d;
  char line[200];
  std::snprintf(line, sizeof line, "%.6f %.6f %.9f %.9f 0 0 0 %.9f\n", backwards ? to.t : from.t,
                backwards ? from.t : to.t, written.x, written.y, written.theta);
  return line;
}

}  // namespace

TEST(Relations, AnInvertedRelationIsTheSameRelationTheOtherWayRound) {
  TempDir dir("relations");
  const auto path = arc();
  wallslam::test::write_file(dir / "r.txt", relation_line(path[2], path[9], false) + relation_line(path[4], path[15], true));
  const auto rel = eval::read_relations(dir / "r.txt");
  ASSERT_EQ(rel.size(), 2u);
  EXPECT_TRUE(rel[1].inverted);
  EXPECT_LT(rel[1].t1, rel[1].t2);
  const auto s = eval::relation_error(path, rel, 0.05);
  EXPECT_EQ(s.used, 2u);
  EXPECT_EQ(s.inverted, 1u);
  EXPECT_LT(s.trans_mean, 1e-6);
  EXPECT_LT(s.rot_mean, 1e-5);
}

TEST(Relations, RelationsWithoutAnEstimateNearTheirTimesAreCountedByWhy) {
  TempDir dir("relations_skip");
  auto path = arc();
  auto late = path[20];
  late.t += 3;  // after the estimate ends
  wallslam::test::write_file(dir / "r.txt", relation_line(path[2], path[9], false) + relation_line(path[3], late, false));
  const auto rel = eval::read_relations(dir / "r.txt");
  // Estimates 0.1 s off the relation times: outside a 0.05 s max_dt, inside 0.2 s.
  for (auto& p : path) p.t += 0.1;
  const auto tight = eval::relation_error(path, rel, 0.05);
  EXPECT_EQ(tight.used, 0u);
  EXPECT_EQ(tight.no_pose_at_t1, 2u);
  const auto loose = eval::relation_error(path, rel, 0.2);
  EXPECT_EQ(loose.used, 1u);
  EXPECT_EQ(loose.no_pose_at_t2, 1u);
}

TEST(HeadingSteps, AJumpTheReferenceDoesNotHaveIsFoundAndASharedTurnIsNot) {
  // The same path twice: the estimate turned by the whole path as a block
  // (the alignment's business, not a jump), then one pose turned by 8°.
  std::vector<eval::PosePair> pairs;
  for (const auto& p : arc()) {
    const geometry::Pose2 gt = eval::to_pose2(p);
    pairs.push_back({p.t, {gt.x, gt.y, geometry::wrap_angle(gt.theta + 0.3)}, gt});
  }
  const auto clean = eval::heading_step_error(pairs, 5.0 * geometry::kPi / 180.0);
  EXPECT_EQ(clean.steps, pairs.size() - 1);
  EXPECT_LT(clean.max_error, 1e-12);
  EXPECT_EQ(clean.over_threshold, 0u);
  pairs[7].est.theta += 8.0 * geometry::kPi / 180.0;
  const auto jumped = eval::heading_step_error(pairs, 5.0 * geometry::kPi / 180.0);
  EXPECT_NEAR(jumped.max_error * 180.0 / geometry::kPi, 8.0, 1e-9);
  EXPECT_EQ(jumped.over_threshold, 2u);  // into the turned pose and out of it
}
