#pragma once
// The estimator under the SLAM front end: a state of the robot's planar pose
// and map points (2 coordinates each, by stable id), with prediction,
// measurement updates on the pose and a few points, and augmentation.
// Implemented by the EKF (plugins/filters/ekf) and the compressed EKF with a
// chain of local maps (plugins/filters/cekf), which must give the same
// answer.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wallslam::filters {

using Vec2 = Eigen::Vector2d;

// How new points enter the state (ALGORITHMS §2, paper §III).
enum class InitMethod {
  Paper,          // scan-fit variance plus pose variance; correlation to the pose only
  LargeVariance,  // a large variance, no correlation: consistent, forgets the first view
  Full,           // the textbook augmentation: correlated with everything through the pose
};

// A numerical problem met by a backend (the step it happened at, and what).
using HealthReport = std::function<void(const std::string& what)>;

class FilterBackend {
 public:
  virtual ~FilterBackend() = default;

  // A copy of the whole estimate, for going back in time (feature repair).
  virtual std::unique_ptr<FilterBackend> clone() const = 0;

  virtual void reset(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov) = 0;
  // pose <- pose (+) delta (delta in the robot frame), delta ~ N(., delta_cov).
  virtual void predict(const Eigen::Vector3d& delta, const Eigen::Matrix3d& delta_cov) = 0;

  virtual Eigen::Vector3d pose() const = 0;
  virtual Eigen::Matrix3d pose_cov() const = 0;
  // A point's estimate: current, or (compressed filter) as of its local map.
  virtual Vec2 point(int id) const = 0;
  virtual Eigen::Matrix2d point_cov(int id) const = 0;
  virtual bool has_point(int id) const = 0;
  virtual bool is_current(int id) const = 0;
  virtual std::vector<int> point_ids() const = 0;

  // Brings points up to date before a measurement uses them.
  virtual void activate(const std::vector<int>& ids) = 0;
  // Innovation covariance H P H^T + R of a measurement on the pose and the
  // (active) points `ids`; H has 3 + 2 |ids| columns.
  virtual Eigen::MatrixXd innovation_cov(const std::vector<int>& ids, const Eigen::MatrixXd& h,
                                         const Eigen::MatrixXd& r) const = 0;
  // Kalman update; false (and no change) if S is not positive definite.
  virtual bool update(const std::vector<int>& ids, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& h,
                      const Eigen::MatrixXd& r) = 0;
  // Adds points with means `means`, Jacobian of the means to the pose
  // `g_pose` (2k x 3) and measurement covariance `c` (2k x 2k). Returns ids.
  virtual std::vector<int> add_points(const std::vector<Vec2>& means, const Eigen::MatrixXd& g_pose,
                                      const Eigen::MatrixXd& c, InitMethod method, double large_variance) = 0;
  // Slides a point along the line from `anchor` through it, to
  //     p <- anchor + s (p - anchor),
  // carrying the covariance through that linear map (a wall seen to extend
  // further keeps the uncertainty of its direction; a plain shift would
  // make it look more certain). Both points must be current.
  virtual void extend_point(int id, int anchor, double s) = 0;

  // Makes every point current (no-op for the EKF).
  virtual void global_update() = 0;
  virtual int chain_depth() const { return 0; }
  // True when every point's estimate holds every update so far.
  virtual bool complete() const { return true; }
  // 0: in the visible map (current); k: in the k-th local map down the chain.
  virtual int point_level(int) const { return 0; }
  virtual int global_updates() const { return 0; }
  virtual std::size_t state_size() const = 0;

  // The whole state [pose; points in `ids` order] with its covariance;
  // requires every point current (after global_update()).
  virtual void full_state(Eigen::VectorXd& x, Eigen::MatrixXd& p, std::vector<int>& ids) const = 0;

  void set_health_report(HealthReport report) { report_ = std::move(report); }

 protected:
  void report(const std::string& what) const {
    if (report_) report_(what);
  }

 private:
  HealthReport report_;
};

// Owns a backend; a copy of it is a copy of the whole estimate (so that the
// front end around it copies as a value).
class BackendCopy : public std::unique_ptr<FilterBackend> {
 public:
  BackendCopy(std::unique_ptr<FilterBackend> p) : std::unique_ptr<FilterBackend>(std::move(p)) {}
  BackendCopy(const BackendCopy& o) : std::unique_ptr<FilterBackend>(o ? o->clone() : nullptr) {}
  BackendCopy& operator=(const BackendCopy& o) {
    if (this != &o) std::unique_ptr<FilterBackend>::reset(o ? o->clone().release() : nullptr);
    return *this;
  }
  BackendCopy(BackendCopy&&) noexcept = default;
  BackendCopy& operator=(BackendCopy&&) noexcept = default;
};

// Makes a matrix exactly symmetric, in place (no temporary).
void symmetrize(Eigen::MatrixXd& m);

// The update of a covariance, p <- p - w pht' made exactly symmetric, in one
// pass over p: the same numbers as `p -= w * pht.transpose()` followed by
// symmetrize(p), each product summed in the same order (w and pht n x m).
void subtract_symmetric(Eigen::MatrixXd& p, const Eigen::MatrixXd& w, const Eigen::MatrixXd& pht);

// The first of the states `idx` whose variance has gone negative (beyond
// rounding), if any; a variance of exactly zero (a state fixed by
// definition, like the first pose) is fine.
std::optional<Eigen::Index> negative_variance(const Eigen::MatrixXd& p, const std::vector<Eigen::Index>& idx);

// The pose composition and its Jacobians (shared by both backends).
struct PoseStep {
  Eigen::Vector3d pose;
  Eigen::Matrix3d j_pose;   // d new / d old
  Eigen::Matrix3d noise;    // J_delta Q J_delta^T in the world frame
};
PoseStep compose_pose(const Eigen::Vector3d& pose, const Eigen::Vector3d& delta, const Eigen::Matrix3d& delta_cov);

}  // namespace wallslam::filters
