#pragma once
// Point-to-line ICP between two planar scans with the dead-reckoned motion
// as a prior: the motion that best puts the new scan's points on the lines
// of the previous scan's, weighed against the odometry by their
// covariances (one Gauss-Newton problem). Where the scans pin nothing down
// (a long corridor along its length) the prior keeps the odometry; the
// covariance returned says which directions the scans did fix.

#include <Eigen/Core>
#include <vector>

namespace wallslam::filters {

struct IcpOptions {
  int max_iterations = 30;
  double max_distance = 0.5;       // m: the first iterations' correspondence distance
  double min_distance = 0.15;      // m: what it shrinks to as the match settles
  double point_sigma = 0.03;       // m: a point's distance from its line
  // Residuals of neighbouring points are not independent (one wall, one
  // bias): the scans count as at most this many independent points.
  double effective_points = 5;
  // A reference point's line: its neighbours in beam order, up to
  // `normal_neighbours` on each side, as long as each is within
  // normal_radius + normal_radius_per_m * range of the one before.
  int normal_neighbours = 3;
  double normal_radius = 0.25;     // m
  double normal_radius_per_m = 0.05;
  double max_line_residual = 0.03; // m: a reference point's neighbours this straight, or no line there
  int min_matches = 40;            // fewer matched points: no result
  double min_match_fraction = 0.2; // of the new scan's points (a turn of 45 deg in place leaves 0.2-0.3 of them paired)
};

// A scan in the robot frame: its points in beam order, and where each lies
// on a line, the unit normal there (zero where the neighbourhood is not
// straight).
struct LineScan {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> normals;
  static LineScan from_points(std::vector<Eigen::Vector2d> points, const IcpOptions& options);
  // Appends `other`'s points and normals, moved by (x, y, theta) =
  // `pose` (other's frame in this one's).
  void append(const LineScan& other, const Eigen::Vector3d& pose);
};

struct IcpResult {
  bool ok = false;          // converged with enough matches
  Eigen::Vector3d motion{0, 0, 0};  // dx, dy, dtheta of the new scan's frame in the reference's
  Eigen::Matrix3d cov = Eigen::Matrix3d::Identity();
  int matches = 0;
  double match_fraction = 0;
  double rms_residual = 0;  // m, over the matches
  int iterations = 0;
  double prior_mahalanobis2 = 0;  // of the result from the prior (its chi-square, 3 dof)
};

// Aligns `scan` onto `reference` starting from (and pulled towards) the
// prior motion with covariance `prior_cov`.
IcpResult match_scans(const LineScan& reference, const std::vector<Eigen::Vector2d>& scan,
                      const Eigen::Vector3d& prior, const Eigen::Matrix3d& prior_cov, const IcpOptions& options);

}  // namespace wallslam::filters
