#pragma once
// Planar poses (x, y, theta) and their composition.

#include <Eigen/Core>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::geometry {

struct Pose2 {
  double x = 0, y = 0, theta = 0;

  // this ⊕ d: apply a motion d expressed in this pose's frame.
  Pose2 compose(const Pose2& d) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * d.x - s * d.y, y + s * d.x + c * d.y, wrap_angle(theta + d.theta)};
  }
  Pose2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, wrap_angle(-theta)};
  }
  // ⊖: the motion from `from` to this, in from's frame.
  Pose2 relative_to(const Pose2& from) const { return from.inverse().compose(*this); }
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }
  Eigen::Vector2d inverse_transform(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double dx = p.x() - x, dy = p.y() - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  Eigen::Vector2d position() const { return {x, y}; }
};

}  // namespace wallslam::geometry
