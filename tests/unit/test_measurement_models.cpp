// Measurement models against numeric differentiation, and the placement of
// points as the inverse of their image.

#include <gtest/gtest.h>

#include <cmath>

#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/tilt.hpp"
#include "measurement_models.hpp"

using namespace wallslam;
using namespace wallslam::filters;

namespace {

SensorGeometry tilted() {
  SensorGeometry g;
  g.mount_x = 0.35;
  g.mount_y = 0.05;
  g.mount_z = 0.55;
  g.mount_yaw = 0.1;
  g.pitch = 0.2;
  g.roll = -0.12;
  return g;
}

// Numeric Jacobian of f: R^k -> R^m at x (central differences, angles wrapped).
template <class F>
Eigen::MatrixXd numeric(F f, const Eigen::VectorXd& x, std::vector<bool> angular) {
  const Eigen::VectorXd y0 = f(x);
  Eigen::MatrixXd j(y0.size(), x.size());
  const double h = 1e-6;
  for (Eigen::Index c = 0; c < x.size(); ++c) {
    Eigen::VectorXd a = x, b = x;
    a(c) += h;
    b(c) -= h;
    Eigen::VectorXd d = f(a) - f(b);
    for (Eigen::Index r = 0; r < d.size(); ++r)
      if (angular[static_cast<std::size_t>(r)]) d(r) = geometry::wrap_angle(d(r));
    j.col(c) = d / (2 * h);
  }
  return j;
}

}  // namespace

TEST(MeasurementModels, WallJacobianMatchesNumeric) {
  const SensorGeometry g = tilted();
  for (const auto& [p0, p1] : {std::pair<Vec2, Vec2>{{8, -3}, {9, 6}}, {{4, 5}, {-3, 6}}, {{-2, -7}, {6, -6.5}}}) {
    Eigen::VectorXd x(7);
    x << 1.0, -0.5, 0.4, p0.x(), p0.y(), p1.x(), p1.y();
    auto f = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
      return predict_wall(v.head<3>(), v.segment<2>(3), v.segment<2>(5), g).z;
    };
    const WallPrediction w = predict_wall(x.head<3>(), p0, p1, g);
    ASSERT_TRUE(w.valid);
    EXPECT_GE(w.z.x(), 0);
    EXPECT_LT((numeric(f, x, {false, true}) - w.jacobian).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(MeasurementModels, WallLineAgreesWithTheTiltedScanPlane) {
  // A wall seen straight ahead at 5 m, the robot level: rho = 5 - laser offset.
  SensorGeometry g;
  g.mount_x = 0.35;
  const WallPrediction w = predict_wall({0, 0, 0}, {5, -3}, {5, 3}, g);
  EXPECT_NEAR(w.z.x(), 4.65, 1e-12);
  EXPECT_NEAR(w.z.y(), 0.0, 1e-12);
  // Pitched by 20 deg the same wall is further in the scan plane: sec(pitch).
  g.pitch = geometry::deg2rad(20);
  const double offset = geometry::mount_horizontal_offset({0.35, 0, 0}, g.pitch, 0).x();
  EXPECT_NEAR(predict_wall({0, 0, 0}, {5, -3}, {5, 3}, g).z.x(), (5 - offset) / std::cos(g.pitch), 1e-12);
}

TEST(MeasurementModels, BearingAndRangeBearingJacobians) {
  const SensorGeometry g = tilted();
  Eigen::VectorXd x(5);
  x << 1.0, -0.5, 0.4, 7.0, 3.0;
  auto fb = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return Eigen::VectorXd::Constant(1, predict_bearing(v.head<3>(), v.segment<2>(3), g).bearing);
  };
  EXPECT_LT((numeric(fb, x, {true}) - predict_bearing(x.head<3>(), x.segment<2>(3), g).jacobian).cwiseAbs().maxCoeff(),
            1e-6);
  auto frb = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return predict_range_bearing(v.head<3>(), v.segment<2>(3), 0.2, -0.1, 0.3).z;
  };
  EXPECT_LT((numeric(frb, x, {false, true}) - predict_range_bearing(x.head<3>(), x.segment<2>(3), 0.2, -0.1, 0.3).jacobian)
                .cwiseAbs()
                .maxCoeff(),
            1e-6);
}

TEST(MeasurementModels, PlacementInvertsTheImageWithJacobians) {
  const SensorGeometry g = tilted();
  const Eigen::Vector3d pose(2, 1, -0.7);
  const Vec2 world(9, -4);
  const PointImage im = point_image(pose, world, g);
  const PointPlacement back = place_point(pose, im.q, g);
  EXPECT_LT((back.point - world).norm(), 1e-12);
  Eigen::VectorXd x(5);
  x << pose, im.q;
  auto f = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return place_point(v.head<3>(), v.segment<2>(3), g).point; };
  const Eigen::MatrixXd j = numeric(f, x, {false, false});
  EXPECT_LT((j.leftCols<3>() - back.dpoint_dpose).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((j.rightCols<2>() - back.dpoint_dq).cwiseAbs().maxCoeff(), 1e-6);
  // And the image's own Jacobians.
  auto fi = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd { return point_image(v.head<3>(), v.segment<2>(3), g).q; };
  Eigen::VectorXd y(5);
  y << pose, world;
  const Eigen::MatrixXd ji = numeric(fi, y, {false, false});
  EXPECT_LT((ji.leftCols<3>() - im.dq_dpose).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((ji.rightCols<2>() - im.dq_dpoint).cwiseAbs().maxCoeff(), 1e-6);
}
