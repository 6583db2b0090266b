#pragma once
// How well the filter's covariances fit its errors, where the true poses
// are known (a simulation): the normalised estimation error squared of each
// published pose against the true pose of its time,
//   NEES = e' P^-1 e,   e = (x, y, heading) estimated minus true,
// whose mean is 3 (2 for the position alone, 1 for the heading) when the
// covariances are right, and is at or below 7.81 (the 3-dof 95 % bound) for
// 95 % of the poses. Only in the truth's own frame: a filter that does not
// start at the first true pose (anchor: ground_truth) is not compared.

#include <cstdint>
#include <map>

#include <Eigen/Core>

#include "wallslam/eval/consistency.hpp"

namespace wallslam::sinks {

struct ConsistencyReport {
  int64_t poses = 0;          // compared
  double nees = 0;            // mean, 3 dof
  double position_nees = 0;   // mean, 2 dof
  double heading_nees = 0;    // mean, 1 dof
  double within_95 = 0;       // share of poses at or below 7.81
  bool frames_differ = false; // the first pose was not at the truth's: nothing compared
};

class PoseConsistency {
 public:
  void add_truth(int64_t utime, const Eigen::Vector3d& pose);
  // An estimate and its covariance (x, y, heading); compared with the true
  // pose of the same time, if one came.
  void add_estimate(int64_t utime, const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov);
  ConsistencyReport report() const;

 private:
  std::map<int64_t, Eigen::Vector3d> truth_;  // recent true poses by time
  bool started_ = false, frames_differ_ = false;
  double bound_95_ = eval::chi2_quantile(0.95, 3);  // the 3-dof 95 % bound, about 7.81
  int64_t n_ = 0, within_ = 0;
  double sum_ = 0, sum_position_ = 0, sum_heading_ = 0;
};

}  // namespace wallslam::sinks
