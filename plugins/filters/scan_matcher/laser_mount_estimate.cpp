#include "laser_mount_estimate.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

namespace {

// One matched turn: (R(phi) - I) m = y.
struct TurnEquation {
  Eigen::Matrix2d b;
  Eigen::Vector2d y;
};

std::vector<TurnEquation> match_turns(const std::vector<TurnPair>& pairs, const LaserMountOptions& options) {
  std::vector<TurnEquation> equations;
  // The prior barely holds the translation: that is what is measured.
  const Eigen::Matrix3d prior_cov = Eigen::Vector3d(0.3 * 0.3, 0.3 * 0.3, std::pow(geometry::deg2rad(10.0), 2)).asDiagonal();
  for (const TurnPair& p : pairs) {
    const LineScan reference = LineScan::from_points(p.first, options.icp);
    const IcpResult m = match_scans(reference, p.second, p.robot_motion, prior_cov, options.icp);
    if (!m.ok) continue;
    const double c = std::cos(m.motion.z()), s = std::sin(m.motion.z());
    TurnEquation e;
    e.b << c - 1, -s, s, c - 1;
    e.y = m.motion.head<2>() - p.robot_motion.head<2>();
    equations.push_back(e);
  }
  return equations;
}

struct MountFit {
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();  // sum of b^T b
  std::vector<double> residuals;
};

MountFit fit(const std::vector<TurnEquation>& equations, const std::vector<char>& use) {
  MountFit f;
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < equations.size(); ++k) {
    if (!use[k]) continue;
    f.normal += equations[k].b.transpose() * equations[k].b;
    rhs += equations[k].b.transpose() * equations[k].y;
  }
  f.offset = f.normal.ldlt().solve(rhs);
  for (const TurnEquation& e : equations) f.residuals.push_back((e.y - e.b * f.offset).norm());
  return f;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

bool is_turn_in_place(const Eigen::Vector3d& robot_motion, const LaserMountOptions& options) {
  const double turn = std::abs(robot_motion.z());
  return robot_motion.head<2>().norm() <= options.max_shift && turn >= geometry::deg2rad(options.min_turn_deg) &&
         turn <= geometry::deg2rad(options.max_turn_deg);
}

LaserMountEstimate estimate_laser_mount(const std::vector<TurnPair>& pairs, const LaserMountOptions& options) {
  LaserMountEstimate out;
  const std::vector<TurnEquation> equations = match_turns(pairs, options);
  out.pairs = static_cast<int>(equations.size());
  if (out.pairs < std::max(2, options.min_pairs)) return out;
  std::vector<char> use(equations.size(), 1);
  MountFit f = fit(equations, use);
  // Once more without the matches that failed.
  const double bound = std::min(options.max_residual, std::max(0.01, options.outlier_factor * median(f.residuals)));
  for (std::size_t k = 0; k < equations.size(); ++k) use[k] = f.residuals[k] <= bound;
  out.used = static_cast<int>(std::count(use.begin(), use.end(), 1));
  if (out.used < std::max(2, options.min_pairs)) return out;
  f = fit(equations, use);
  double sum2 = 0;
  for (std::size_t k = 0; k < equations.size(); ++k)
    if (use[k]) sum2 += f.residuals[k] * f.residuals[k];
  const double variance = sum2 / std::max(1, 2 * out.used - 2);  // per equation, two per pair
  const Eigen::Matrix2d cov = variance * f.normal.inverse();
  out.offset = f.offset;
  out.sigma = cov.diagonal().cwiseSqrt();
  out.rms_residual = std::sqrt(sum2 / out.used);
  const double distance = f.offset.norm();
  if (distance >= options.min_offset) {
    const Eigen::Vector2d u = f.offset / distance;
    out.significant = distance >= options.significance * std::sqrt(u.dot(cov * u));
  }
  return out;
}

}  // namespace wallslam::filters
