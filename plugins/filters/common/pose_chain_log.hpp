#pragma once
// What the filter did at each scan, kept for smoothing the trajectory at the
// end of the run (trajectory_smoother.hpp): the motion it predicted with
// (and the doubt it added to it), and every measurement it applied, each
// with the map feature it was applied to. A filter's estimate of a past
// pose never learns what later scans found (a loop closed, a heading put
// right at the next building); this record is what lets it.
//
// Copies are cheap: the filter is copied at every checkpoint of the feature
// repair, and the steps recorded so far are shared, in sealed blocks, by
// every copy (a copy's own steps are its own).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "measurement_models.hpp"

namespace wallslam::filters {

// A wall line (rho, alpha) seen from the step's pose.
struct WallSighting {
  int wall = -1;
  Eigen::Vector2d z;
  Eigen::Matrix2d r;
  SensorGeometry geometry;
};

// The bearing of a wall's real end (a map point) seen from the step's pose.
struct EndSighting {
  int point = -1;
  double bearing = 0, variance = 0;
  SensorGeometry geometry;
};

// Range and bearing of a point landmark from a sensor at (sx, sy, syaw) on the robot.
struct LandmarkSighting {
  int point = -1;
  Eigen::Vector2d z;
  Eigen::Matrix2d r;
  double sx = 0, sy = 0, syaw = 0;
};

struct ScanStep {
  int64_t utime = 0;
  // The motion from the step before, robot frame, and its covariance (with
  // any doubt the filter added to the pose at this step); none at the first
  // step and where the filter did not move (a restart of the dead reckoning).
  bool moved = false;
  Eigen::Vector3d delta = Eigen::Vector3d::Zero();
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  double pitch = 0, roll = 0;
  // The filter's estimate once the step's measurements were in (what it
  // published), its covariance, and whether it was lost then.
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();
  Eigen::Matrix3d estimate_cov = Eigen::Matrix3d::Zero();
  bool lost = false;
  std::vector<WallSighting> walls;
  std::vector<EndSighting> ends;
  std::vector<LandmarkSighting> landmarks;
};

class PoseChainLog {
 public:
  // The prior of the first pose.
  void start(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov);
  // The filter's estimate that closes a step: its pose once the step's
  // measurements were in, the covariance, whether it was lost.
  struct Estimate {
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    bool lost = false;
  };
  // A new step; `previous` closes the one before (the filter's estimate
  // before this motion).
  void step(int64_t utime, bool moved, const Eigen::Vector3d& delta, const Eigen::Matrix3d& q, double pitch,
            double roll, const Estimate& previous);
  // Noise added to the current step's pose (a doubt), world-frame
  // position sigma isotropic, so the same in the motion's frame.
  void add_doubt(const Eigen::Matrix3d& q);
  void wall(const WallSighting& s);
  void end(const EndSighting& s);
  void landmark(const LandmarkSighting& s);

  bool empty() const { return sealed_.empty() && open_.empty(); }
  std::size_t size() const { return sealed_steps_ + open_.size(); }
  const Eigen::Vector3d& prior() const { return prior_; }
  const Eigen::Matrix3d& prior_cov() const { return prior_cov_; }
  // Every step in order; the last one closed by `now` (the filter's
  // estimate now) in the copy returned.
  std::vector<ScanStep> steps(const Estimate& now) const;

 private:
  static constexpr std::size_t kBlock = 256;
  static void close(ScanStep& s, const Estimate& e);
  ScanStep* current() { return open_.empty() ? nullptr : &open_.back(); }
  Eigen::Vector3d prior_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d prior_cov_ = Eigen::Matrix3d::Identity();
  std::vector<std::shared_ptr<const std::vector<ScanStep>>> sealed_;
  std::size_t sealed_steps_ = 0;
  std::vector<ScanStep> open_;
};

}  // namespace wallslam::filters
