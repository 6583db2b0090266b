#pragma once
// Filter consistency: normalized estimation error squared (NEES) averaged
// over Monte Carlo runs, against the chi-square bounds (ALGORITHMS §7).

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "wallslam/io/tum.hpp"

namespace wallslam::eval {

// Quantile p of the chi-square distribution with k degrees of freedom
// (Wilson-Hilferty; within a fraction of a percent for k >= 3).
double chi2_quantile(double p, double k);

struct AneesBounds {
  double lower = 0, upper = 0;
};
// Two-sided 95 % bounds of the average NEES of `runs` runs of a `dof`-dim
// state: chi2(runs * dof) / runs.
AneesBounds anees_bounds(std::size_t runs, std::size_t dof, double confidence = 0.95);

struct AneesReport {
  std::size_t runs = 0, steps = 0, samples = 0;
  double anees = 0;            // over every sample of every run
  AneesBounds step_bounds;     // for one step's average over the runs
  double fraction_in_bounds = 0;  // of the steps
  AneesBounds overall_bounds;  // for the average over every sample
};

// nees[r][k]: NEES of run r at step k. Steps are compared across runs up to
// the shortest run.
AneesReport anees_report(const std::vector<std::vector<double>>& nees, std::size_t dof);

// A planar pose estimate with its covariance (x, y, theta).
struct PoseWithCovariance {
  double t = 0;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};
// The CSV of trajectory_writer's covariance_file. Throws core::InputError
// with the line of a malformed row.
std::vector<PoseWithCovariance> read_pose_covariances(const std::filesystem::path& file);

// NEES of one planar pose error (x, y, heading) under its covariance: of the
// whole pose (3 dof), of the position alone (2) and of the heading alone
// (1). Nothing for a covariance that is not positive definite or has a
// variance below 1e-12 (the fixed first pose).
struct PoseNees {
  double pose = 0, position = 0, heading = 0;
};
std::optional<PoseNees> nees_of(const Eigen::Vector3d& error, const Eigen::Matrix3d& cov);

// NEES of each estimate against the ground-truth pose within max_dt of it
// (estimates with a singular covariance, e.g. the fixed first pose, are
// left out).
std::vector<double> pose_nees(const std::vector<PoseWithCovariance>& est, const std::vector<core::io::StampedPose>& gt,
                              double max_dt);

}  // namespace wallslam::eval
