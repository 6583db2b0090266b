#pragma once
// Psi and theta of the compressed filter, summed in extended precision.
//
// The covariance of the map outside the visible map is later formed as
// P_BB0 - P_BA0 Psi P_A0B, a difference that cancels most of its digits once
// the map is well known. Summed in doubles, the rounding of thousands of
// small increments shows up there amplified (a few 1e-9 relative after a few
// thousand updates, more than the EKF equivalence allows); in long double it
// stays below 1e-11. Each increment H'S^-1H is symmetric and of rank m (one
// or two rows), so only the lower triangle is summed, with 2m products per
// element.

#include <vector>

#include <Eigen/Core>

namespace wallslam::filters {

using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LongVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

class InformationSum {
 public:
  void set_zero(Eigen::Index n) {
    psi_ = LongMatrix::Zero(n, n);
    theta_ = LongVector::Zero(n);
  }
  // Grows to n states, the new rows and columns zero.
  void grow(Eigen::Index n) {
    const Eigen::Index n0 = psi_.rows();
    psi_.conservativeResize(n, n);
    psi_.bottomRows(n - n0).setZero();
    psi_.rightCols(n - n0).setZero();
    theta_.conservativeResize(n);
    theta_.tail(n - n0).setZero();
  }
  // Psi and theta given (Psi symmetric; its lower triangle is kept).
  void assign(const LongMatrix& psi, const LongVector& theta) {
    psi_ = psi.triangularView<Eigen::Lower>();
    theta_ = theta;
  }
  // Psi += a' b and theta += b' nu, where b = S^-1 a (m x n each).
  void add(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::VectorXd& nu) {
    const Eigen::Index n = psi_.rows(), m = a.rows();
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = j; i < n; ++i) {
        // Both halves of the (in exact arithmetic symmetric) product: b is
        // S^-1 a rounded, and the average keeps the rounding symmetric.
        long double s = 0;
        for (Eigen::Index k = 0; k < m; ++k)
          s += static_cast<long double>(a(k, i)) * b(k, j) + static_cast<long double>(a(k, j)) * b(k, i);
        psi_(i, j) += 0.5L * s;
      }
    for (Eigen::Index i = 0; i < n; ++i) {
      long double s = 0;
      for (Eigen::Index k = 0; k < m; ++k) s += static_cast<long double>(b(k, i)) * nu(k);
      theta_(i) += s;
    }
  }
  // Psi, both triangles.
  LongMatrix psi() const {
    LongMatrix full = psi_.triangularView<Eigen::Lower>();
    full.triangularView<Eigen::StrictlyUpper>() = psi_.transpose().triangularView<Eigen::StrictlyUpper>();
    return full;
  }
  // Psi on the states `idx` (both triangles), without forming all of it.
  LongMatrix psi_block(const std::vector<Eigen::Index>& idx) const {
    const auto n = static_cast<Eigen::Index>(idx.size());
    LongMatrix b(n, n);
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = 0; i < n; ++i) {
        const auto r = idx[static_cast<std::size_t>(i)], c = idx[static_cast<std::size_t>(j)];
        b(i, j) = r >= c ? psi_(r, c) : psi_(c, r);
      }
    return b;
  }
  const LongVector& theta() const { return theta_; }
  bool is_zero() const { return psi_.isZero(0) && theta_.isZero(0); }

 private:
  LongMatrix psi_;   // lower triangle used
  LongVector theta_;
};

}  // namespace wallslam::filters
