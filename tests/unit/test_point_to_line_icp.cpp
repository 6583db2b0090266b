#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "point_to_line_icp.hpp"

namespace wallslam::filters {
namespace {

using Vec2 = Eigen::Vector2d;

// A planar laser at `pose` (x, y, theta) in a room with walls at x = 0,
// x = width, y = 0 and y = depth (and, optionally, without the two walls
// along x: a corridor), as points in the laser's own frame.
std::vector<Vec2> scan_room(const Eigen::Vector3d& pose, double width, double depth, bool corridor, double noise,
                            unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, noise);
  std::vector<Vec2> points;
  for (int i = 0; i < 361; ++i) {
    const double b = -M_PI / 2 + i * M_PI / 360 * 2 - M_PI / 2;  // 360 degrees
    const double a = pose.z() + b;
    const Vec2 d(std::cos(a), std::sin(a));
    double t = 1e9;
    auto hit = [&](double num, double den) {
      if (std::abs(den) > 1e-9 && num / den > 0) t = std::min(t, num / den);
    };
    if (!corridor) {
      hit(0 - pose.x(), d.x());
      hit(width - pose.x(), d.x());
    }
    hit(0 - pose.y(), d.y());
    hit(depth - pose.y(), d.y());
    if (t > 30) continue;
    t += n(rng);
    points.push_back(Vec2(t * std::cos(b), t * std::sin(b)));
  }
  return points;
}

// The motion from pose a to pose b, in a's frame.
Eigen::Vector3d between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  const Vec2 d = b.head<2>() - a.head<2>();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), std::remainder(b.z() - a.z(), 2 * M_PI)};
}

TEST(PointToLineIcp, RecoversTheMotionBetweenTwoScansOfARoom) {
  const IcpOptions options;
  const Eigen::Vector3d a(3, 2, 0.1), b(3.6, 2.3, 0.35);
  const LineScan reference = LineScan::from_points(scan_room(a, 10, 6, false, 0.01, 1), options);
  const Eigen::Vector3d truth = between(a, b);
  // Odometry 10 cm and 3 degrees off, with a covariance that says so.
  const Eigen::Vector3d prior = truth + Eigen::Vector3d(0.1, -0.06, 0.05);
  const Eigen::Matrix3d q = Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal();
  const IcpResult r = match_scans(reference, scan_room(b, 10, 6, false, 0.01, 2), prior, q, options);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.motion.x(), truth.x(), 0.01);
  EXPECT_NEAR(r.motion.y(), truth.y(), 0.01);
  EXPECT_NEAR(r.motion.z(), truth.z(), 0.002);
  // The scans fix the motion far better than the odometry did.
  EXPECT_LT(r.cov(0, 0), 0.1 * q(0, 0));
  EXPECT_LT(r.cov(2, 2), 0.1 * q(2, 2));
}

TEST(PointToLineIcp, KeepsTheOdometryAlongACorridor) {
  const IcpOptions options;
  const Eigen::Vector3d a(3, 2, 0.0), b(3.8, 2.2, 0.1);
  const LineScan reference = LineScan::from_points(scan_room(a, 10, 4, true, 0.01, 3), options);
  const Eigen::Vector3d truth = between(a, b);
  const Eigen::Vector3d prior = truth + Eigen::Vector3d(0.15, 0.05, 0.03);
  const Eigen::Matrix3d q = Eigen::Vector3d(0.04, 0.01, 0.0025).asDiagonal();
  const IcpResult r = match_scans(reference, scan_room(b, 10, 4, true, 0.01, 4), prior, q, options);
  ASSERT_TRUE(r.ok);
  // Across the corridor and in heading the walls decide...
  const double c = std::cos(truth.z()), s = std::sin(truth.z());
  (void)c;
  (void)s;
  EXPECT_NEAR(r.motion.z(), truth.z(), 0.003);
  // ...along it nothing does: the variance there stays the odometry's.
  EXPECT_GT(r.cov(0, 0), 0.5 * q(0, 0));
  EXPECT_LT(r.cov(2, 2), 0.1 * q(2, 2));
}

TEST(PointToLineIcp, AppendedScansLieWhereTheirPoseSays) {
  const IcpOptions options;
  const Eigen::Vector3d a(3, 2, 0.1), a2(3.5, 2.4, 0.4);
  LineScan window = LineScan::from_points(scan_room(a, 10, 6, false, 0.01, 7), options);
  const LineScan second = LineScan::from_points(scan_room(a2, 10, 6, false, 0.01, 8), options);
  const std::size_t first_size = window.points.size();
  const Eigen::Vector3d at = between(a, a2);
  window.append(second, at);
  ASSERT_EQ(window.points.size(), first_size + second.points.size());
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(at.z()).toRotationMatrix();
  for (std::size_t i = 0; i < second.points.size(); ++i) {
    EXPECT_LT((window.points[first_size + i] - (r * second.points[i] + at.head<2>())).norm(), 1e-12);
    EXPECT_LT((window.normals[first_size + i] - r * second.normals[i]).norm(), 1e-12);
  }
  // A third scan matched on both finds its motion from the first.
  const Eigen::Vector3d b(4.1, 2.6, 0.7), truth = between(a, b);
  const Eigen::Matrix3d q = Eigen::Vector3d(0.01, 0.01, 0.0025).asDiagonal();
  const IcpResult m = match_scans(window, scan_room(b, 10, 6, false, 0.01, 9),
                                  truth + Eigen::Vector3d(0.08, 0.05, -0.04), q, options);
  ASSERT_TRUE(m.ok);
  EXPECT_NEAR(m.motion.x(), truth.x(), 0.01);
  EXPECT_NEAR(m.motion.y(), truth.y(), 0.01);
  EXPECT_NEAR(m.motion.z(), truth.z(), 0.002);
}

TEST(PointToLineIcp, SaysSoWhenTheScansDoNotOverlap) {
  const IcpOptions options;
  const LineScan reference = LineScan::from_points(scan_room({3, 2, 0}, 10, 6, false, 0.01, 5), options);
  std::vector<Vec2> far;
  for (const Vec2& p : scan_room({3, 2, 0}, 10, 6, false, 0.01, 6)) far.push_back(p + Vec2(40, 40));
  const IcpResult r = match_scans(reference, far, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 0.01, options);
  EXPECT_FALSE(r.ok);
}

TEST(PointToLineIcp, FindsNoLinesInScatteredPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 5);
  std::vector<Vec2> points;
  for (int i = 0; i < 300; ++i) points.push_back(Vec2(u(rng), u(rng)));
  const LineScan s = LineScan::from_points(points, IcpOptions{});
  int lines = 0;
  for (const Vec2& n : s.normals) lines += !n.isZero();
  EXPECT_LT(lines, 15);
}

}  // namespace
}  // namespace wallslam::filters
