#include "point_to_line_icp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

namespace {

using Vec2 = Eigen::Vector2d;

// Points binned in square cells, for the neighbours within one cell size.
class PointGrid {
 public:
  PointGrid(const std::vector<Vec2>& points, double cell) : points_(points), cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[key(cell_of(points[i].x()), cell_of(points[i].y()))].push_back(i);
  }

  // Every point within `radius` (<= the cell size) of `p`.
  template <class Visit>
  void near(const Vec2& p, double radius, Visit visit) const {
    const long cx = cell_of(p.x()), cy = cell_of(p.y());
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (std::size_t i : it->second)
          if ((points_[i] - p).squaredNorm() <= radius * radius) visit(i);
      }
  }

 private:
  long cell_of(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long long key(long x, long y) { return (static_cast<long long>(x) << 32) ^ (y & 0xffffffffLL); }
  const std::vector<Vec2>& points_;
  double cell_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

struct Match {
  std::size_t point, line;
};

std::vector<Match> correspondences(const LineScan& reference, const PointGrid& grid, const std::vector<Vec2>& scan,
                                   const Eigen::Vector3d& x, double radius) {
  const Eigen::Matrix2d r = rotation(x.z());
  std::vector<Match> matches;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Vec2 p = r * scan[i] + x.head<2>();
    double best = radius * radius;
    std::size_t line = reference.points.size();
    grid.near(p, radius, [&](std::size_t j) {
      if (reference.normals[j].isZero()) return;
      const double d = (reference.points[j] - p).squaredNorm();
      if (d <= best) {
        best = d;
        line = j;
      }
    });
    if (line < reference.points.size()) matches.push_back({i, line});
  }
  return matches;
}

}  // namespace

LineScan LineScan::from_points(std::vector<Eigen::Vector2d> points, const IcpOptions& options) {
  LineScan s;
  s.points = std::move(points);
  s.normals.assign(s.points.size(), Vec2::Zero());
  const long n = static_cast<long>(s.points.size());
  for (long i = 0; i < n; ++i) {
    // The neighbours in beam order, as far as they continue the surface:
    // `normal_radius`, widened with the range (beams part with distance).
    const Vec2& p = s.points[static_cast<std::size_t>(i)];
    const double reach = options.normal_radius + options.normal_radius_per_m * p.norm();
    std::vector<Vec2> near = {p};
    for (int side : {-1, 1})
      for (long k = 1; k <= options.normal_neighbours; ++k) {
        const long j = i + side * k;
        if (j < 0 || j >= n || (s.points[static_cast<std::size_t>(j)] - near.back()).norm() > reach) break;
        near.push_back(s.points[static_cast<std::size_t>(j)]);
      }
    if (near.size() < 4) continue;
    Vec2 mean = Vec2::Zero();
    for (const Vec2& q : near) mean += q;
    mean /= static_cast<double>(near.size());
    Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
    for (const Vec2& q : near) c += (q - mean) * (q - mean).transpose();
    c /= static_cast<double>(near.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(c);
    // Straight enough, and long enough to be a line rather than a blob.
    if (std::sqrt(std::max(0.0, eig.eigenvalues()(0))) > options.max_line_residual) continue;
    if (eig.eigenvalues()(1) < 4 * eig.eigenvalues()(0) + 1e-6) continue;
    s.normals[static_cast<std::size_t>(i)] = eig.eigenvectors().col(0).normalized();
  }
  return s;
}

void LineScan::append(const LineScan& other, const Eigen::Vector3d& pose) {
  const Eigen::Matrix2d r = rotation(pose.z());
  for (std::size_t i = 0; i < other.points.size(); ++i) {
    points.push_back(r * other.points[i] + pose.head<2>());
    normals.push_back(r * other.normals[i]);
  }
}

IcpResult match_scans(const LineScan& reference, const std::vector<Eigen::Vector2d>& scan, const Eigen::Vector3d& prior,
                      const Eigen::Matrix3d& prior_cov, const IcpOptions& options) {
  IcpResult result;
  if (reference.points.empty() || scan.empty()) return result;
  const PointGrid grid(reference.points, options.max_distance);
  const Eigen::Matrix3d prior_info = prior_cov.inverse();
  Eigen::Vector3d x = prior;
  double radius = options.max_distance;
  Eigen::Matrix3d h = prior_info;
  std::vector<Match> matches;
  const double huber = 2 * options.point_sigma;
  for (int it = 0; it < options.max_iterations; ++it) {
    result.iterations = it + 1;
    matches = correspondences(reference, grid, scan, x, radius);
    if (static_cast<int>(matches.size()) < options.min_matches) break;
    const double scale = std::min(1.0, options.effective_points / static_cast<double>(matches.size())) /
                         (options.point_sigma * options.point_sigma);
    const Eigen::Matrix2d r = rotation(x.z());
    const Eigen::Matrix2d dr = rotation(x.z() + geometry::kPi / 2);  // d(rotation)/d(theta)
    h = prior_info;
    Eigen::Vector3d dx = x - prior;
    dx.z() = geometry::angle_diff(x.z(), prior.z());
    Eigen::Vector3d g = prior_info * dx;
    double sum_sq = 0;
    for (const Match& m : matches) {
      const Vec2& n = reference.normals[m.line];
      const double e = n.dot(r * scan[m.point] + x.head<2>() - reference.points[m.line]);
      const Eigen::Vector3d j(n.x(), n.y(), n.dot(dr * scan[m.point]));
      const double w = scale * (std::abs(e) <= huber ? 1.0 : huber / std::abs(e));
      h += w * j * j.transpose();
      g += w * j * e;
      sum_sq += e * e;
    }
    const Eigen::Vector3d step = -h.ldlt().solve(g);
    x += step;
    x.z() = geometry::wrap_angle(x.z());
    result.rms_residual = std::sqrt(sum_sq / static_cast<double>(matches.size()));
    // Settled: the step is a small fraction of its own uncertainty. (In
    // metres it need not become small: along a corridor the nearest
    // neighbours swap from one iteration to the next, and the match goes
    // back and forth by millimetres where nothing fixes it.)
    const bool settled = step.dot(h * step) < 0.01;
    if (settled && radius <= options.min_distance) {
      result.ok = true;
      break;
    }
    if (settled || it >= 2) radius = std::max(options.min_distance, 0.8 * radius);
  }
  result.matches = static_cast<int>(matches.size());
  result.match_fraction = static_cast<double>(matches.size()) / static_cast<double>(scan.size());
  result.ok = result.ok && result.matches >= options.min_matches && result.match_fraction >= options.min_match_fraction;
  result.motion = x;
  result.cov = h.inverse();
  Eigen::Vector3d dx = x - prior;
  dx.z() = geometry::angle_diff(x.z(), prior.z());
  result.prior_mahalanobis2 = dx.dot(prior_info * dx);
  return result;
}

}  // namespace wallslam::filters
