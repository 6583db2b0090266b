#include "wallslam/map/filter_backend.hpp"

#include <cmath>
#include <stdexcept>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::map {

InitMethod parse_init_method(const std::string& name) {
  if (name == "paper") return InitMethod::Paper;
  if (name == "large_variance") return InitMethod::LargeVariance;
  if (name == "full") return InitMethod::Full;
  throw std::invalid_argument("unknown initialisation '" + name + "' (paper, large_variance or full)");
}

void symmetrize(Eigen::MatrixXd& m) {
  const Eigen::Index n = m.rows();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < j; ++i) {
      const double v = 0.5 * (m(i, j) + m(j, i));
      m(i, j) = v;
      m(j, i) = v;
    }
}

PoseStep compose_pose(const Eigen::Vector3d& pose, const Eigen::Vector3d& d, const Eigen::Matrix3d& q) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  PoseStep step;
  step.pose = Eigen::Vector3d(pose.x() + c * d.x() - s * d.y(), pose.y() + s * d.x() + c * d.y(),
                              geometry::wrap_angle(pose.z() + d.z()));
  step.j_pose = Eigen::Matrix3d::Identity();
  step.j_pose(0, 2) = -s * d.x() - c * d.y();
  step.j_pose(1, 2) = c * d.x() - s * d.y();
  Eigen::Matrix3d j_delta = Eigen::Matrix3d::Identity();
  j_delta.topLeftCorner<2, 2>() << c, -s, s, c;
  step.noise = j_delta * q * j_delta.transpose();
  return step;
}

}  // namespace wallslam::map
