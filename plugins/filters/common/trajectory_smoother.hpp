#pragma once
// The trajectory smoothed against the final map, at the end of a run.
//
// A filter's pose at a scan holds what was known then: the drift before a
// loop closed, the heading a cluttered room lost before the next building
// put it right. The map at the end holds all of it. Every pose of the run is
// re-estimated together, by Gauss-Newton, from
//   - the motions the filter predicted with (each with its covariance and
//     the doubt the filter added at that scan), between consecutive poses;
//   - every measurement the filter applied (wall lines, real wall ends,
//     landmarks), against the final estimate of the feature it was applied
//     to, the feature's own uncertainty added to the measurement's;
//   - the first pose's prior.
// The map is held fixed, so each pose meets only its neighbours: the normal
// equations are block-tridiagonal, solved in O(scans) per iteration.
// Measurements are weighed by
// Huber's rule (a wall applied once and moved since does not drag its pose);
// the filter's associations are kept as they were.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "pose_chain_log.hpp"

namespace wallslam::filters {

struct SmootherOptions {
  bool enabled = true;           // the SLAM node smooths at the end of its run
  int max_iterations = 15;
  double huber_sigmas = 3.0;     // measurements beyond this many sigmas weigh as a linear loss
  double outlier_chi2 = 13.8;    // 2 dof 99.9 %: counted as outliers at the end (1 dof: its 1-dof equivalent)
  double tolerance = 1e-6;       // m and rad: a step smaller than this has converged
  double still_sigma = 1e-4;     // m and rad: steps where the filter did not move are held this close
};

// The final map as the smoother reads it.
struct SmootherMap {
  struct Wall {
    int p0 = -1, p1 = -1;
    Vec2 a = Vec2::Zero(), b = Vec2::Zero();
    Eigen::Matrix4d cov = Eigen::Matrix4d::Zero();  // of (a, b)
  };
  struct Point {
    Vec2 p = Vec2::Zero();
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  };
  std::unordered_map<int, Wall> walls;    // live walls by id (removed ones absent)
  std::unordered_map<int, Point> points;  // by point id
};

struct SmoothedTrajectory {
  std::vector<Eigen::Vector3d> poses;
  int iterations = 0;
  bool converged = false;
  int64_t measurements = 0;  // used
  int64_t outliers = 0;      // of those, beyond outlier_chi2 at the solution
  int64_t unmapped = 0;      // measurements of features no longer in the map (not used)
  double max_shift_m = 0;    // largest move of a pose from the filter's estimate
};

SmoothedTrajectory smooth_trajectory(const std::vector<ScanStep>& steps, const Eigen::Vector3d& prior,
                                     const Eigen::Matrix3d& prior_cov, const SmootherMap& map,
                                     const SmootherOptions& options);

}  // namespace wallslam::filters
