#include "ekf_backend.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

void EkfBackend::reset(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov) {
  x_ = pose;
  p_ = cov;
  index_.clear();
  ids_.clear();
  steps_ = 0;
}

void EkfBackend::predict(const Eigen::Vector3d& delta, const Eigen::Matrix3d& delta_cov) {
  const filters::PoseStep s = filters::compose_pose(x_.head<3>(), delta, delta_cov);
  x_.head<3>() = s.pose;
  const Eigen::Index n = x_.size();
  // Pose rows and columns only: the map does not move.
  const Eigen::MatrixXd cross = s.j_pose * p_.topRightCorner(3, n - 3);
  p_.topRightCorner(3, n - 3) = cross;
  p_.bottomLeftCorner(n - 3, 3) = cross.transpose();
  p_.topLeftCorner<3, 3>() = s.j_pose * p_.topLeftCorner<3, 3>() * s.j_pose.transpose() + s.noise;
  ++steps_;
}

filters::Vec2 EkfBackend::point(int id) const { return x_.segment<2>(index_.at(id)); }

Eigen::Matrix2d EkfBackend::point_cov(int id) const {
  const Eigen::Index i = index_.at(id);
  return p_.block<2, 2>(i, i);
}

std::vector<Eigen::Index> EkfBackend::state_indices(const std::vector<int>& ids) const {
  std::vector<Eigen::Index> idx = {0, 1, 2};
  for (int id : ids) {
    const Eigen::Index i = index_.at(id);
    idx.push_back(i);
    idx.push_back(i + 1);
  }
  return idx;
}

Eigen::MatrixXd EkfBackend::innovation_cov(const std::vector<int>& ids, const Eigen::MatrixXd& h,
                                           const Eigen::MatrixXd& r) const {
  const auto idx = state_indices(ids);
  return h * p_(idx, idx) * h.transpose() + r;
}

bool EkfBackend::update(const std::vector<int>& ids, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& h,
                        const Eigen::MatrixXd& r) {
  ++steps_;
  const auto idx = state_indices(ids);
  const Eigen::MatrixXd pht = p_(Eigen::all, idx) * h.transpose();  // n x m
  const Eigen::MatrixXd s = h * pht(idx, Eigen::all) + r;
  const Eigen::LLT<Eigen::MatrixXd> llt(s);
  if (llt.info() != Eigen::Success) {
    report("step " + std::to_string(steps_) + ": innovation covariance not positive definite; update skipped");
    return false;
  }
  const Eigen::MatrixXd w = llt.solve(pht.transpose()).transpose();  // P H^T S^-1
  x_ += w * innovation;
  x_(2) = geometry::wrap_angle(x_(2));
  filters::subtract_symmetric(p_, w, pht);
  if (const auto bad = filters::negative_variance(p_, idx))
    report("step " + std::to_string(steps_) + ": covariance lost positive definiteness (state " + std::to_string(*bad) + ")");
  return true;
}

std::vector<int> EkfBackend::add_points(const std::vector<filters::Vec2>& means, const Eigen::MatrixXd& g_pose,
                                        const Eigen::MatrixXd& c, filters::InitMethod method, double large_variance) {
  const Eigen::Index n = x_.size(), k = static_cast<Eigen::Index>(2 * means.size());
  x_.conservativeResize(n + k);
  p_.conservativeResize(n + k, n + k);
  p_.rightCols(k).setZero();
  p_.bottomRows(k).setZero();
  std::vector<int> ids;
  for (std::size_t i = 0; i < means.size(); ++i) {
    const Eigen::Index at = n + 2 * static_cast<Eigen::Index>(i);
    x_.segment<2>(at) = means[i];
    const int id = next_id_++;
    index_[id] = at;
    ids_.push_back(id);
    ids.push_back(id);
  }
  switch (method) {
    case filters::InitMethod::Full: {
      const Eigen::MatrixXd cross = g_pose * p_.topLeftCorner(3, n);  // k x n: through the pose
      p_.bottomLeftCorner(k, n) = cross;
      p_.topRightCorner(n, k) = cross.transpose();
      p_.bottomRightCorner(k, k) = g_pose * p_.topLeftCorner<3, 3>() * g_pose.transpose() + c;
      break;
    }
    case filters::InitMethod::Paper: {
      const Eigen::MatrixXd cross = g_pose * p_.topLeftCorner<3, 3>();  // k x 3: the pose only
      p_.bottomLeftCorner(k, 3) = cross;
      p_.topRightCorner(3, k) = cross.transpose();
      p_.bottomRightCorner(k, k) = g_pose * p_.topLeftCorner<3, 3>() * g_pose.transpose() + c;
      break;
    }
    case filters::InitMethod::LargeVariance:
      p_.bottomRightCorner(k, k) = large_variance * Eigen::MatrixXd::Identity(k, k);
      break;
  }
  return ids;
}

void EkfBackend::extend_point(int id, int anchor, double s) {
  const Eigen::Index i = index_.at(id), a = index_.at(anchor);
  x_.segment<2>(i) = x_.segment<2>(a) + s * (x_.segment<2>(i) - x_.segment<2>(a));
  // P <- F P F^T with F the identity but for rows i: (1 - s) at a, s at i.
  const Eigen::MatrixXd rows = (1 - s) * p_.middleRows<2>(a) + s * p_.middleRows<2>(i);
  p_.middleRows<2>(i) = rows;
  const Eigen::MatrixXd cols = (1 - s) * p_.middleCols<2>(a) + s * p_.middleCols<2>(i);
  p_.middleCols<2>(i) = cols;
  filters::symmetrize(p_);
}

void EkfBackend::full_state(Eigen::VectorXd& x, Eigen::MatrixXd& p, std::vector<int>& ids) const {
  x = x_;
  p = p_;
  ids = ids_;
}

}  // namespace wallslam::filters
