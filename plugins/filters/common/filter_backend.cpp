#include "filter_backend.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

std::optional<Eigen::Index> negative_variance(const Eigen::MatrixXd& p, const std::vector<Eigen::Index>& idx) {
  double scale = 0;
  for (Eigen::Index i : idx) scale = std::max(scale, std::abs(p(i, i)));
  for (Eigen::Index i : idx)
    if (!(p(i, i) >= -1e-12 * scale)) return i;  // also catches NaN
  return std::nullopt;
}

namespace {

// p <- p - w pht', made symmetric, with m (the columns of w and pht) fixed
// at compile time when it is 1 or 2 (M = 0: any). The factors come
// transposed, a row's m numbers side by side.
template <int M>
void subtract_symmetric_m(Eigen::MatrixXd& p, const Eigen::MatrixXd& wt, const Eigen::MatrixXd& ptt) {
  const Eigen::Index m = M > 0 ? M : wt.rows();
  const double* w = wt.data();
  const double* q = ptt.data();
  // (w pht')(i, j), summed as Eigen's product kernels sum it: the terms in
  // order, the first added to zero.
  const auto outer = [&](Eigen::Index i, Eigen::Index j) {
    double acc = 0;
    for (Eigen::Index k = 0; k < m; ++k) acc += w[i * m + k] * q[j * m + k];
    return acc;
  };
  // Tile by tile, so that both a tile and its mirror stay in cache (a plain
  // double loop walks one of them across rows: a cache miss per element on
  // large maps); an element and its mirror are read and written once,
  // instead of once by the product and once more to symmetrise.
  constexpr Eigen::Index kTile = 64;
  const Eigen::Index n = p.rows();
  for (Eigen::Index j0 = 0; j0 < n; j0 += kTile)
    for (Eigen::Index i0 = 0; i0 <= j0; i0 += kTile) {
      const Eigen::Index j1 = std::min(n, j0 + kTile), i1 = std::min(n, i0 + kTile);
      for (Eigen::Index j = j0; j < j1; ++j) {
        double* col = &p(0, j);
        for (Eigen::Index i = i0; i < std::min(i1, j); ++i) {
          const double v = 0.5 * ((col[i] - outer(i, j)) + (p(j, i) - outer(j, i)));
          col[i] = v;
          p(j, i) = v;
        }
        if (j >= i0 && j < i1) col[j] -= outer(j, j);
      }
    }
}

}  // namespace

void symmetrize(Eigen::MatrixXd& m) {
  // The update with nothing to subtract: each entry and its mirror become
  // their mean, the diagonal stays.
  const Eigen::MatrixXd none(0, m.rows());  // the factors transposed, m = 0
  subtract_symmetric_m<0>(m, none, none);
}

void subtract_symmetric(Eigen::MatrixXd& p, const Eigen::MatrixXd& w, const Eigen::MatrixXd& pht) {
  const Eigen::MatrixXd wt = w.transpose(), ptt = pht.transpose();
  if (w.cols() == 1) subtract_symmetric_m<1>(p, wt, ptt);
  else if (w.cols() == 2) subtract_symmetric_m<2>(p, wt, ptt);
  else subtract_symmetric_m<0>(p, wt, ptt);
}

PoseStep compose_pose(const Eigen::Vector3d& pose, const Eigen::Vector3d& d, const Eigen::Matrix3d& q) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  PoseStep step;
  step.pose = Eigen::Vector3d(pose.x() + c * d.x() - s * d.y(), pose.y() + s * d.x() + c * d.y(),
                              geometry::wrap_angle(pose.z() + d.z()));
  step.j_pose = Eigen::Matrix3d::Identity();
  step.j_pose(0, 2) = -s * d.x() - c * d.y();
  step.j_pose(1, 2) = c * d.x() - s * d.y();
  Eigen::Matrix3d j_delta = Eigen::Matrix3d::Identity();
  j_delta.topLeftCorner<2, 2>() << c, -s, s, c;
  step.noise = j_delta * q * j_delta.transpose();
  return step;
}

}  // namespace wallslam::filters
