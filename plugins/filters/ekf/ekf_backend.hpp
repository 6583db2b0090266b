#pragma once
// The full EKF over the pose and every map point: one dense covariance.
// Prediction costs O(n), an update O(n^2) for n states.

#include <unordered_map>

#include "filter_backend.hpp"

namespace wallslam::filters {

class EkfBackend : public filters::FilterBackend {
 public:
  std::unique_ptr<FilterBackend> clone() const override { return std::make_unique<EkfBackend>(*this); }
  void reset(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov) override;
  void predict(const Eigen::Vector3d& delta, const Eigen::Matrix3d& delta_cov) override;
  Eigen::Vector3d pose() const override { return x_.head<3>(); }
  Eigen::Matrix3d pose_cov() const override { return p_.topLeftCorner<3, 3>(); }
  filters::Vec2 point(int id) const override;
  Eigen::Matrix2d point_cov(int id) const override;
  bool has_point(int id) const override { return index_.count(id) > 0; }
  bool is_current(int id) const override { return has_point(id); }
  std::vector<int> point_ids() const override { return ids_; }
  void activate(const std::vector<int>&) override {}
  Eigen::MatrixXd innovation_cov(const std::vector<int>& ids, const Eigen::MatrixXd& h,
                                 const Eigen::MatrixXd& r) const override;
  bool update(const std::vector<int>& ids, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& h,
              const Eigen::MatrixXd& r) override;
  std::vector<int> add_points(const std::vector<filters::Vec2>& means, const Eigen::MatrixXd& g_pose,
                              const Eigen::MatrixXd& c, filters::InitMethod method, double large_variance) override;
  void extend_point(int id, int anchor, double s) override;
  void global_update() override {}
  std::size_t state_size() const override { return static_cast<std::size_t>(x_.size()); }
  void full_state(Eigen::VectorXd& x, Eigen::MatrixXd& p, std::vector<int>& ids) const override;

 private:
  std::vector<Eigen::Index> state_indices(const std::vector<int>& ids) const;

  Eigen::VectorXd x_ = Eigen::VectorXd::Zero(3);
  Eigen::MatrixXd p_ = Eigen::MatrixXd::Zero(3, 3);
  std::unordered_map<int, Eigen::Index> index_;  // point id -> offset in x_
  std::vector<int> ids_;                         // in state order
  int next_id_ = 0;
  long steps_ = 0;
};

}  // namespace wallslam::filters
