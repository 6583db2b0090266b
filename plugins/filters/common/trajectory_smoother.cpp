#include "trajectory_smoother.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

namespace {

using geometry::angle_diff;
using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

constexpr double kBearingOutlierChi2 = 10.8;  // 1 dof, 99.9 %
// A line or bearing whose angle is this far from the final map's is a
// measurement of something else (a wall seen from its other side, a flip of
// the line's normal through the sensor): not used.
constexpr double kGrossAngle = 0.5;  // rad

// The normal equations H d = g of the linearised problem: diagonal blocks,
// the blocks between each pose and the one before, the gradient side.
struct NormalEquations {
  std::vector<Mat3> diagonal, before;  // before[k]: block (k-1, k); before[0] unused
  std::vector<Vec3> g;
  double cost = 0;
  int64_t measurements = 0, unmapped = 0;
  // Every sighting in the steps' order gets an index: those `rejected`
  // (the outliers of a solution before) are left out, and `outlier` says
  // which are beyond the gate at this linearisation.
  std::size_t next_index = 0;
  const std::vector<char>* rejected = nullptr;
  std::vector<char> outlier;
  explicit NormalEquations(std::size_t n) : diagonal(n, Mat3::Zero()), before(n, Mat3::Zero()), g(n, Vec3::Zero()) {}
};

// One measurement on pose k: residual r = h(x) - z, its Jacobian, its
// covariance. Huber-weighted.
template <int M>
void add_measurement(NormalEquations& ne, std::size_t k, std::size_t index, const Eigen::Matrix<double, M, 1>& r,
                     const Eigen::Matrix<double, M, 3>& j, const Eigen::Matrix<double, M, M>& cov,
                     const SmootherOptions& options, double outlier_chi2) {
  const Eigen::Matrix<double, M, M> w = cov.inverse();
  const double chi2 = r.dot(w * r);
  if (!std::isfinite(chi2)) return;
  if (ne.outlier.size() <= index) ne.outlier.resize(index + 1, 0);
  ne.outlier[index] = chi2 > outlier_chi2;
  if (ne.rejected && index < ne.rejected->size() && (*ne.rejected)[index]) return;
  const double chi = std::sqrt(chi2), k_h = options.huber_sigmas;
  const double weight = chi <= k_h ? 1.0 : k_h / chi;
  ne.cost += chi <= k_h ? chi2 : 2 * k_h * chi - k_h * k_h;
  ++ne.measurements;
  const Eigen::Matrix<double, 3, M> jtw = weight * j.transpose() * w;
  ne.diagonal[k] += jtw * j;
  ne.g[k] -= jtw * r;
}

// A (distance, angle) measurement of a feature of N coordinates (a wall's
// line: its two ends; a landmark: its point), whose own covariance is added
// to the measurement's.
template <int N>
void add_distance_angle(NormalEquations& ne, std::size_t k, std::size_t index, const Eigen::Vector2d& predicted,
                        const Eigen::Matrix<double, 2, 3 + N>& jacobian, const Eigen::Matrix<double, N, N>& feature_cov,
                        const Eigen::Vector2d& z, const Eigen::Matrix2d& r, const SmootherOptions& options) {
  const Eigen::Vector2d residual(predicted.x() - z.x(), angle_diff(predicted.y(), z.y()));
  if (std::abs(residual.y()) > kGrossAngle) return;
  const Eigen::Matrix<double, 2, N> jf = jacobian.template rightCols<N>();
  const Eigen::Matrix2d cov = r + jf * feature_cov * jf.transpose();
  const Eigen::Matrix<double, 2, 3> jpose = jacobian.template leftCols<3>();
  add_measurement<2>(ne, k, index, residual, jpose, cov, options, options.outlier_chi2);
}

// The feature a measurement was applied to, if it is still in the map.
template <class Table>
const typename Table::mapped_type* mapped(const Table& table, int id, NormalEquations& ne) {
  const auto it = table.find(id);
  if (it != table.end()) return &it->second;
  ++ne.unmapped;
  return nullptr;
}

void add_walls(NormalEquations& ne, std::size_t k, const Vec3& pose, const ScanStep& step, const SmootherMap& map,
               const SmootherOptions& options) {
  for (const WallSighting& s : step.walls) {
    const std::size_t index = ne.next_index++;
    const SmootherMap::Wall* w = mapped(map.walls, s.wall, ne);
    if (!w) continue;
    const WallPrediction pred = predict_wall(pose, w->a, w->b, s.geometry);
    if (pred.valid) add_distance_angle<4>(ne, k, index, pred.z, pred.jacobian, w->cov, s.z, s.r, options);
  }
}

void add_ends(NormalEquations& ne, std::size_t k, const Vec3& pose, const ScanStep& step, const SmootherMap& map,
              const SmootherOptions& options) {
  for (const EndSighting& s : step.ends) {
    const std::size_t index = ne.next_index++;
    const SmootherMap::Point* p = mapped(map.points, s.point, ne);
    if (!p) continue;
    const BearingPrediction pred = predict_bearing(pose, p->p, s.geometry);
    Eigen::Matrix<double, 1, 1> r(angle_diff(pred.bearing, s.bearing));
    if (std::abs(r(0)) > kGrossAngle) continue;
    const Eigen::Matrix<double, 1, 2> jp = pred.jacobian.rightCols<2>();
    Eigen::Matrix<double, 1, 1> cov(s.variance + (jp * p->cov * jp.transpose())(0, 0));
    const Eigen::Matrix<double, 1, 3> j = pred.jacobian.leftCols<3>();
    add_measurement<1>(ne, k, index, r, j, cov, options, kBearingOutlierChi2);
  }
}

void add_landmarks(NormalEquations& ne, std::size_t k, const Vec3& pose, const ScanStep& step,
                   const SmootherMap& map, const SmootherOptions& options) {
  for (const LandmarkSighting& s : step.landmarks) {
    const std::size_t index = ne.next_index++;
    const SmootherMap::Point* p = mapped(map.points, s.point, ne);
    if (!p) continue;
    const RangeBearingPrediction pred = predict_range_bearing(pose, p->p, s.sx, s.sy, s.syaw);
    add_distance_angle<2>(ne, k, index, pred.z, pred.jacobian, p->cov, s.z, s.r, options);
  }
}

Mat3 regularised(const Mat3& c, double sigma) { return c + sigma * sigma * Mat3::Identity(); }

// The motion from pose a to pose b in a's frame: h = (R(a)^T (b - a), b.theta - a.theta).
void add_motion(NormalEquations& ne, std::size_t k, const Vec3& a, const Vec3& b, const Vec3& delta, const Mat3& q) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  const Eigen::Vector2d d = b.head<2>() - a.head<2>();
  Vec3 r(c * d.x() + s * d.y() - delta.x(), -s * d.x() + c * d.y() - delta.y(), angle_diff(b.z() - a.z(), delta.z()));
  Mat3 ja, jb;  // of h with respect to a and to b
  ja << -c, -s, -s * d.x() + c * d.y(), s, -c, -c * d.x() - s * d.y(), 0, 0, -1;
  jb << c, s, 0, -s, c, 0, 0, 0, 1;
  const Mat3 w = q.inverse();
  ne.cost += r.dot(w * r);
  ne.diagonal[k - 1] += ja.transpose() * w * ja;
  ne.diagonal[k] += jb.transpose() * w * jb;
  ne.before[k] += ja.transpose() * w * jb;
  ne.g[k - 1] -= ja.transpose() * w * r;
  ne.g[k] -= jb.transpose() * w * r;
}

struct Problem {
  const std::vector<ScanStep>& steps;
  const Vec3& prior;
  const Mat3& prior_cov;
  const SmootherMap& map;
  const SmootherOptions& options;
};

NormalEquations linearise(const Problem& p, const std::vector<Vec3>& poses, const std::vector<char>* rejected) {
  const SmootherOptions& options = p.options;
  NormalEquations ne(p.steps.size());
  ne.rejected = rejected;
  const Mat3 still = Mat3::Zero();
  for (std::size_t k = 0; k < p.steps.size(); ++k) {
    const ScanStep& step = p.steps[k];
    if (k == 0) {
      const Vec3 r(poses[0].x() - p.prior.x(), poses[0].y() - p.prior.y(), angle_diff(poses[0].z(), p.prior.z()));
      const Mat3 w = regularised(p.prior_cov + (step.moved ? step.q : still), options.still_sigma).inverse();
      ne.cost += r.dot(w * r);
      ne.diagonal[0] += w;
      ne.g[0] -= w * r;
    } else {
      add_motion(ne, k, poses[k - 1], poses[k], step.moved ? step.delta : Vec3::Zero(),
                 regularised(step.moved ? step.q : still, options.still_sigma));
    }
    add_walls(ne, k, poses[k], step, p.map, options);
    add_ends(ne, k, poses[k], step, p.map, options);
    add_landmarks(ne, k, poses[k], step, p.map, options);
  }
  return ne;
}

// Solves the block-tridiagonal system (block Gaussian elimination forward,
// substitution back).
std::vector<Vec3> solve(const NormalEquations& ne) {
  const std::size_t n = ne.g.size();
  std::vector<Mat3> s_inv(n);
  std::vector<Vec3> y(n), d(n);
  Mat3 s = ne.diagonal[0];
  y[0] = ne.g[0];
  s_inv[0] = s.ldlt().solve(Mat3::Identity());
  for (std::size_t k = 1; k < n; ++k) {
    const Mat3 m = ne.before[k].transpose() * s_inv[k - 1];
    s = ne.diagonal[k] - m * ne.before[k];
    y[k] = ne.g[k] - m * y[k - 1];
    s_inv[k] = s.ldlt().solve(Mat3::Identity());
  }
  d[n - 1] = s_inv[n - 1] * y[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) d[k] = s_inv[k] * (y[k] - ne.before[k + 1] * d[k + 1]);
  return d;
}

std::vector<Vec3> moved_by(const std::vector<Vec3>& poses, const std::vector<Vec3>& d, double f) {
  std::vector<Vec3> out(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    out[k] = poses[k] + f * d[k];
    out[k].z() = geometry::wrap_angle(out[k].z());
  }
  return out;
}

bool finite(const std::vector<Vec3>& d) {
  return std::all_of(d.begin(), d.end(), [](const Vec3& v) { return v.allFinite(); });
}

struct Solution {
  std::vector<Vec3> poses;
  NormalEquations ne{0};
  int iterations = 0;
  bool converged = false;
};

// Gauss-Newton from `start`, each step halved (a few times) while it raises the cost.
Solution gauss_newton(const Problem& p, std::vector<Vec3> start, const std::vector<char>* rejected) {
  Solution out;
  out.poses = std::move(start);
  out.ne = linearise(p, out.poses, rejected);
  for (int it = 0; it < p.options.max_iterations; ++it) {
    const std::vector<Vec3> d = solve(out.ne);
    if (!finite(d)) break;
    bool took = false;
    for (double f = 1.0; f > 0.05; f *= 0.5) {
      std::vector<Vec3> trial = moved_by(out.poses, d, f);
      NormalEquations next = linearise(p, trial, rejected);
      if (next.cost <= out.ne.cost) {
        out.poses = std::move(trial);
        out.ne = std::move(next);
        took = true;
        break;
      }
    }
    ++out.iterations;
    double largest = 0;
    for (const Vec3& v : d) largest = std::max(largest, v.cwiseAbs().maxCoeff());
    // Settled: the step is negligible, or no part of it lowers the cost.
    if (!took || largest < p.options.tolerance) {
      out.converged = true;
      break;
    }
  }
  return out;
}

}  // namespace

SmoothedTrajectory smooth_trajectory(const std::vector<ScanStep>& steps, const Eigen::Vector3d& prior,
                                     const Eigen::Matrix3d& prior_cov, const SmootherMap& map,
                                     const SmootherOptions& options) {
  SmoothedTrajectory out;
  if (steps.empty()) return out;
  std::vector<Vec3> poses;
  poses.reserve(steps.size());
  for (const ScanStep& s : steps) poses.push_back(s.estimate);
  const Problem problem{steps, prior, prior_cov, map, options};
  // Huber's weights bound what a measurement of something else can do, not
  // all of it: the measurements beyond the gate at that solution are left
  // out, and the poses solved again without them.
  Solution first = gauss_newton(problem, poses, nullptr);
  const std::vector<char> rejected = first.ne.outlier;
  const bool again = std::any_of(rejected.begin(), rejected.end(), [](char c) { return c != 0; });
  Solution last = again ? gauss_newton(problem, first.poses, &rejected) : std::move(first);
  out.iterations = (again ? first.iterations : 0) + last.iterations;
  out.converged = last.converged;
  out.measurements = last.ne.measurements;
  out.outliers = static_cast<int64_t>(std::count(rejected.begin(), rejected.end(), 1));
  out.unmapped = last.ne.unmapped;
  for (std::size_t k = 0; k < steps.size(); ++k)
    out.max_shift_m = std::max(out.max_shift_m, (last.poses[k].head<2>() - steps[k].estimate.head<2>()).norm());
  out.poses = std::move(last.poses);
  return out;
}

}  // namespace wallslam::filters
