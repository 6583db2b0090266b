// Map metrics on hand-made maps with known answers: coverage of the survey,
// corner errors, and the rigid fit of a map onto the survey.

#include <gtest/gtest.h>

#include <cmath>

#include "wallslam/eval/map_metrics.hpp"
#include "wallslam/eval/map_report.hpp"

namespace wallslam::eval {
namespace {

using geometry::Pose2;
using geometry::Segment;
using Vec2 = Eigen::Vector2d;

// A 20 m x 10 m building and, far from it, a 30 m wall running away from
// it (a turn of the map moves it across itself): the survey.
std::vector<Segment> survey() {
  return {{{0, 0}, {20, 0}}, {{20, 0}, {20, 10}}, {{20, 10}, {0, 10}}, {{0, 10}, {0, 0}}, {{40, -20}, {70, -20}}};
}

// The survey as a map (corners shared), moved by `t`; walls listed in
// `keep` only (all by default), every end real.
map::MapFile map_of(const Pose2& t, std::vector<int> keep = {0, 1, 2, 3, 4}) {
  const std::vector<Vec2> corners{{0, 0}, {20, 0}, {20, 10}, {0, 10}, {40, -20}, {70, -20}};
  const int ends[5][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}};
  map::MapFile m;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    map::MapFilePoint p;
    p.id = static_cast<int>(i);
    p.xy = t.transform(corners[i]);
    m.points.push_back(p);
  }
  for (int k : keep) {
    map::MapFileWall w;
    w.id = k;
    w.points[0] = ends[k][0];
    w.points[1] = ends[k][1];
    w.end_real[0] = w.end_real[1] = true;
    m.walls.push_back(w);
  }
  return m;
}

TEST(MapMetrics, ThePerfectMapCoversEverythingWithNoCornerError) {
  const auto m = survey_metrics(map_of({}), survey(), {}, {});
  EXPECT_EQ(m.map_walls, 5u);
  EXPECT_EQ(m.matched_walls, 5u);
  EXPECT_NEAR(m.coverage(), 1.0, 1e-12);
  EXPECT_NEAR(m.seen_length, 90.0, 1e-9);
  EXPECT_NEAR(m.endpoint_err_median, 0.0, 1e-12);
}

TEST(MapMetrics, MissingWallsAndShiftedWallsLowerTheCoverageByTheirLength) {
  // Without the building's north wall (20 m of 90): 70 / 90.
  EXPECT_NEAR(survey_metrics(map_of({}, {0, 1, 3, 4}), survey(), {}, {}).coverage(), 70.0 / 90.0, 1e-9);
  // Everything 0.5 m north: the east-west walls leave their lines; the
  // north-south ones slide along themselves and stay, but for 0.5 m.
  const auto shifted = survey_metrics(map_of({0, 0.5, 0}), survey(), {}, {});
  EXPECT_NEAR(shifted.coverage(), (9.5 + 9.5) / 90.0, 0.01);
  EXPECT_NEAR(shifted.endpoint_err_median, 0.5, 1e-9);
}

TEST(MapMetrics, TheRigidFitUndoesARotationOfTheWholeMap) {
  // Half a degree about the building's corner: the far wall moves 0.35 to
  // 0.6 m across itself.
  const Pose2 turn{0.0, 0.0, 0.5 * M_PI / 180};
  const auto m = map_of(turn);
  EXPECT_LT(survey_metrics(m, survey(), {}, {}).coverage(), 0.8);
  const Pose2 fit = align_map_to_survey(m, survey());
  // The fit is the inverse of the turn.
  const Pose2 back = fit.compose(turn);
  EXPECT_NEAR(back.theta, 0.0, 1e-4);
  EXPECT_NEAR(back.position().norm(), 0.0, 5e-3);
  map::MapFile moved = m;
  for (auto& q : moved.points) q.xy = fit.transform(q.xy);
  EXPECT_NEAR(survey_metrics(moved, survey(), {}, {}).coverage(), 1.0, 1e-9);
}

TEST(MapMetrics, AHintBringsTheFitWithinReachOfATurnTooLargeForICPAlone) {
  // Six degrees about a point 100 m off: every wall 5 m or more away from
  // its own, out of the matching gate.
  const Pose2 turn = Pose2{100, 60, 0}.compose(Pose2{0, 0, 6.0 * M_PI / 180}).compose(Pose2{-100, -60, 0});
  const auto m = map_of(turn);
  const auto coverage_after = [&](const Pose2& fit) {
    return survey_metrics(moved_map(m, fit), survey(), {}, {}).coverage();
  };
  EXPECT_LT(coverage_after(align_map_to_survey(m, survey())), 0.5);
  // A hint half a degree and 0.3 m off (what a path alignment gives): the
  // fit from there finds the exact inverse, and is preferred.
  const Pose2 hint = Pose2{0.3, 0, 0.5 * M_PI / 180}.compose(turn.inverse());
  const Pose2 fit = align_map_to_survey(m, survey(), {}, hint);
  const Pose2 back = fit.compose(turn);
  EXPECT_NEAR(back.theta, 0.0, 1e-4);
  EXPECT_NEAR(back.position().norm(), 0.0, 5e-3);
  EXPECT_NEAR(coverage_after(fit), 1.0, 1e-9);
  // A useless hint does not spoil a fit ICP finds by itself.
  const Pose2 small{0.0, 0.0, 0.5 * M_PI / 180};
  const Pose2 far_hint{30, -30, 0.5};
  const Pose2 kept = align_map_to_survey(map_of(small), survey(), {}, far_hint).compose(small);
  EXPECT_NEAR(kept.theta, 0.0, 1e-4);
}

TEST(MapMetrics, TheFitIsNotPulledByWallsTheSurveyDoesNotHave) {
  // A map right as it is, plus a spurious wall parallel to the building's
  // south wall 1.5 m outside it (a fence, say): the fit stays put.
  auto m = map_of({});
  map::MapFilePoint a, b;
  a.id = 6;
  a.xy = {0, -1.5};
  b.id = 7;
  b.xy = {20, -1.5};
  m.points.push_back(a);
  m.points.push_back(b);
  map::MapFileWall w;
  w.id = 5;
  w.points[0] = 6;
  w.points[1] = 7;
  m.walls.push_back(w);
  const Pose2 fit = align_map_to_survey(m, survey());
  EXPECT_LT(std::abs(fit.theta), 1e-3);
  EXPECT_LT(fit.position().norm(), 0.05);
}

}  // namespace
}  // namespace wallslam::eval

namespace wallslam::eval {
namespace {

// A run whose frame turned: its map and path both rotated by the same small
// turn. As written the far wall is off; in the frame that aligns the path
// with the truth (the ATE's frame) and fitted onto the survey it is exact.
TEST(MapReport, TheTrajectoryFrameUndoesATurnOfMapAndPathTogether) {
  const Pose2 turn{0.3, -0.2, 0.5 * M_PI / 180};
  std::vector<core::io::StampedPose> truth, estimate;
  for (int i = 0; i < 60; ++i) {
    const Pose2 p{-5.0 + i, (i % 20) * 0.5, 0.1 * i};
    truth.push_back(core::io::StampedPose::from_euler(i, p.x, p.y, 0, p.theta, 0, 0));
    const Pose2 q = turn.compose(p);
    estimate.push_back(core::io::StampedPose::from_euler(i, q.x, q.y, 0, q.theta, 0, 0));
  }
  const auto motion = trajectory_alignment(estimate, truth);
  ASSERT_TRUE(motion.has_value());
  EXPECT_NEAR(motion->theta, -turn.theta, 1e-9);

  SurveyScene scene;
  scene.survey = survey();
  const auto j = survey_report(map_of(turn), scene, motion);
  EXPECT_LT(j["map_coverage_frac"].get<double>(), 0.9);
  EXPECT_NEAR(j["map_coverage_trajectory_aligned_frac"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["map_endpoint_err_median_trajectory_aligned_m"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(j["map_trajectory_rotation_deg"].get<double>(), -0.5, 1e-6);
  EXPECT_NEAR(j["map_coverage_aligned_frac"].get<double>(), 1.0, 1e-9);
  // Without a trajectory there is no trajectory frame.
  EXPECT_FALSE(survey_report(map_of(turn), scene, std::nullopt).contains("map_coverage_trajectory_aligned_frac"));
}

TEST(MapReport, NoAlignmentWithoutPosesCloseInTime) {
  const std::vector<core::io::StampedPose> a{core::io::StampedPose::from_euler(0, 0, 0, 0, 0, 0, 0)};
  const std::vector<core::io::StampedPose> b{core::io::StampedPose::from_euler(5, 0, 0, 0, 0, 0, 0)};
  EXPECT_FALSE(trajectory_alignment(a, b).has_value());
}

}  // namespace
}  // namespace wallslam::eval
