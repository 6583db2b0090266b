// The trajectory smoothed against the final map: every pose re-estimated
// from the motions and the measurements the filter applied, the map held
// fixed. And the record of steps it reads, which the filter's copies share.

#include <gtest/gtest.h>

#include <cmath>

#include "pose_chain_log.hpp"
#include "trajectory_smoother.hpp"
#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 compose(const Vec3& a, const Vec3& d) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  return {a.x() + c * d.x() - s * d.y(), a.y() + s * d.x() + c * d.y(), geometry::wrap_angle(a.z() + d.z())};
}

Vec3 between(const Vec3& a, const Vec3& b) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  const Eigen::Vector2d d = b.head<2>() - a.head<2>();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), geometry::angle_diff(b.z(), a.z())};
}

// A 10 m square room: corners are points 0-3, walls 0-3 between them.
SmootherMap room() {
  SmootherMap map;
  const Vec2 corners[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (int k = 0; k < 4; ++k) map.points[k] = {corners[k], 1e-6 * Eigen::Matrix2d::Identity()};
  for (int k = 0; k < 4; ++k) {
    SmootherMap::Wall w;
    w.p0 = k;
    w.p1 = (k + 1) % 4;
    w.a = corners[w.p0];
    w.b = corners[w.p1];
    w.cov = 1e-6 * Eigen::Matrix4d::Identity();
    map.walls[k] = w;
  }
  return map;
}

// A robot driving an arc through the room; its odometry turns 0.01 rad a
// step too far. Every `every`-th step sees the four walls from where it
// really is (exactly, with a small stated noise). The steps' estimates are
// the dead reckoning.
struct Drive {
  std::vector<Vec3> truth;
  std::vector<ScanStep> steps;
};

Drive drive(const SmootherMap& map, int n, int every) {
  Drive d;
  const Eigen::Matrix3d q = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
  Vec3 reckoned(2, 5, 0);
  for (int k = 0; k < n; ++k) {
    const Vec3 truth = k == 0 ? reckoned : compose(d.truth.back(), Vec3(0.1, 0, 0.02));
    ScanStep s;
    s.utime = 1000000 + 200000 * k;
    if (k > 0) {
      s.moved = true;
      s.delta = between(d.truth.back(), truth) + Vec3(0, 0, 0.01);
      s.q = q;
      reckoned = compose(reckoned, s.delta);
    }
    s.estimate = reckoned;
    if (k % every == 0)
      for (const auto& [id, w] : map.walls) {
        const WallPrediction seen = predict_wall(truth, w.a, w.b, SensorGeometry{});
        s.walls.push_back({id, seen.z, Eigen::Vector2d(1e-4, 1e-5).asDiagonal(), SensorGeometry{}});
      }
    d.truth.push_back(truth);
    d.steps.push_back(s);
  }
  return d;
}

double worst_error(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k].head<2>() - b[k].head<2>()).norm());
  return worst;
}

std::vector<Vec3> estimates(const Drive& d) {
  std::vector<Vec3> out;
  for (const ScanStep& s : d.steps) out.push_back(s.estimate);
  return out;
}

const Eigen::Matrix3d kSurePrior = 1e-8 * Eigen::Matrix3d::Identity();

TEST(TrajectorySmoother, PosesBetweenSightingsOfTheMapComeBackOntoTheirPath) {
  const SmootherMap map = room();
  const Drive d = drive(map, 60, 10);
  ASSERT_GT(worst_error(estimates(d), d.truth), 0.5);  // the dead reckoning's drift
  const SmoothedTrajectory t = smooth_trajectory(d.steps, d.truth[0], kSurePrior, map, SmootherOptions{});
  ASSERT_EQ(t.poses.size(), d.steps.size());
  EXPECT_TRUE(t.converged);
  EXPECT_EQ(t.measurements, 24);
  EXPECT_EQ(t.outliers, 0);
  // Between two sightings the odometry's extra turn is shared out, as the
  // motions' covariance says: a few centimetres at most in the middle.
  EXPECT_LT(worst_error(t.poses, d.truth), 0.05);
  EXPECT_GT(t.max_shift_m, 0.5);
}

TEST(TrajectorySmoother, WithoutMeasurementsTheMotionsAreKeptExactly) {
  const SmootherMap map = room();
  Drive d = drive(map, 30, 1000);
  for (ScanStep& s : d.steps) s.walls.clear();
  const SmoothedTrajectory t = smooth_trajectory(d.steps, d.steps[0].estimate, kSurePrior, map, SmootherOptions{});
  EXPECT_TRUE(t.converged);
  EXPECT_LT(worst_error(t.poses, estimates(d)), 1e-9);
}

TEST(TrajectorySmoother, OneMeasurementFarFromTheMapDoesNotDragItsPose) {
  const SmootherMap map = room();
  Drive d = drive(map, 60, 5);
  // A wall 0.8 m nearer than it is (something parked in front of it).
  d.steps[30].walls[0].z.x() -= 0.8;
  auto error_at_30 = [&](const SmootherOptions& o) {
    const SmoothedTrajectory t = smooth_trajectory(d.steps, d.truth[0], kSurePrior, map, o);
    return (t.poses[30].head<2>() - d.truth[30].head<2>()).norm();
  };
  const SmoothedTrajectory robust = smooth_trajectory(d.steps, d.truth[0], kSurePrior, map, SmootherOptions{});
  EXPECT_EQ(robust.outliers, 1);
  EXPECT_LT((robust.poses[30].head<2>() - d.truth[30].head<2>()).norm(), 0.01);
  // Weighed as a Gaussian and never left out, it pulls the pose by a good
  // part of its 0.8 m; Huber's weights alone bound that, and the second
  // solution without the outlier takes it out whatever the weights.
  SmootherOptions plain;
  plain.huber_sigmas = 1e6;
  plain.outlier_chi2 = 1e12;
  EXPECT_GT(error_at_30(plain), 0.1);
  SmootherOptions huber_only = plain;
  huber_only.huber_sigmas = 3;
  EXPECT_LT(error_at_30(huber_only), 0.05);
  SmootherOptions rejection_only = plain;
  rejection_only.outlier_chi2 = 13.8;
  EXPECT_LT(error_at_30(rejection_only), 0.01);
}

TEST(TrajectorySmoother, MeasurementsOfFeaturesNoLongerMappedAreNotUsed) {
  SmootherMap map = room();
  const Drive d = drive(map, 20, 5);
  map.walls.erase(2);  // taken out of the map (seen through)
  const SmoothedTrajectory t = smooth_trajectory(d.steps, d.truth[0], kSurePrior, map, SmootherOptions{});
  EXPECT_EQ(t.unmapped, 4);
  EXPECT_EQ(t.measurements, 12);
}

TEST(PoseChainLog, CopiesShareTheStepsBeforeThemAndKeepTheirOwnAfter) {
  PoseChainLog log;
  log.start(Vec3(1, 2, 0.5), kSurePrior);
  auto estimate = [](int k) { return PoseChainLog::Estimate{Vec3(k, 0, 0), Eigen::Matrix3d::Identity() * k, false}; };
  for (int k = 0; k < 600; ++k) {
    log.step(k, k > 0, Vec3(1, 0, 0), Eigen::Matrix3d::Identity(), 0, 0, estimate(k - 1));
    log.wall({k, Eigen::Vector2d(k, 0), Eigen::Matrix2d::Identity(), SensorGeometry{}});
  }
  PoseChainLog copy = log;
  for (int k = 600; k < 700; ++k) copy.step(k, true, Vec3(2, 0, 0), Eigen::Matrix3d::Identity(), 0, 0, estimate(k - 1));
  log.step(600, true, Vec3(3, 0, 0), Eigen::Matrix3d::Identity(), 0, 0, estimate(599));

  const std::vector<ScanStep> mine = log.steps(estimate(600));
  const std::vector<ScanStep> theirs = copy.steps(estimate(699));
  ASSERT_EQ(mine.size(), 601u);
  ASSERT_EQ(theirs.size(), 700u);
  EXPECT_EQ(log.prior(), Vec3(1, 2, 0.5));
  EXPECT_FALSE(mine[0].moved);
  for (int k = 0; k < 600; ++k) {
    EXPECT_EQ(mine[k].utime, k);
    EXPECT_EQ(mine[k].estimate.x(), k);  // closed by the step after it
    ASSERT_EQ(mine[k].walls.size(), 1u);
    EXPECT_EQ(mine[k].walls[0].wall, k);
    EXPECT_EQ(theirs[k].estimate, mine[k].estimate);
  }
  EXPECT_EQ(mine[600].delta.x(), 3);
  EXPECT_EQ(theirs[600].delta.x(), 2);
  EXPECT_EQ(theirs[699].estimate.x(), 699);
}

TEST(PoseChainLog, ADoubtGrowsTheMotionOfItsStep) {
  PoseChainLog log;
  log.start(Vec3::Zero(), kSurePrior);
  log.step(0, false, Vec3::Zero(), Eigen::Matrix3d::Zero(), 0, 0, {});
  log.step(1, false, Vec3::Zero(), Eigen::Matrix3d::Zero(), 0, 0, {});
  log.add_doubt(Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal());
  const std::vector<ScanStep> s = log.steps({});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[1].moved);  // a zero motion with that noise
  EXPECT_DOUBLE_EQ(s[1].q(0, 0), 0.01);
  EXPECT_DOUBLE_EQ(s[1].q(2, 2), 0.001);
}

}  // namespace
}  // namespace wallslam::filters
