// The fused covariance update of both filters gives the numbers of the
// product and symmetrisation it stands in for, bit for bit: the filters'
// outputs stay byte-identical whichever is used.

#include <gtest/gtest.h>

#include <random>

#include "filter_backend.hpp"

using wallslam::filters::subtract_symmetric;
using wallslam::filters::symmetrize;

namespace {

Eigen::MatrixXd random_matrix(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = normal(rng);
  return m;
}

// A covariance that is symmetric only to rounding, as after a prediction.
Eigen::MatrixXd covariance(std::mt19937& rng, Eigen::Index n) {
  const Eigen::MatrixXd a = random_matrix(rng, n, n);
  Eigen::MatrixXd p = a * a.transpose();
  p += 1e-13 * random_matrix(rng, n, n);
  return p;
}

}  // namespace

TEST(CovarianceUpdate, GivesTheBitsOfTheProductAndItsSymmetrisation) {
  std::mt19937 rng(7);
  // Sizes across the tiles' edges (64), and updates of one, two and three rows.
  for (Eigen::Index n : {1, 3, 7, 63, 64, 65, 130, 203}) {
    for (Eigen::Index m : {1, 2, 3}) {
      const Eigen::MatrixXd p0 = covariance(rng, n);
      const Eigen::MatrixXd w = random_matrix(rng, n, m), pht = random_matrix(rng, n, m);
      Eigen::MatrixXd expected = p0;
      expected.noalias() -= w * pht.transpose();
      symmetrize(expected);
      Eigen::MatrixXd fused = p0;
      subtract_symmetric(fused, w, pht);
      ASSERT_EQ(fused.rows(), n);
      for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index i = 0; i < n; ++i)
          ASSERT_EQ(fused(i, j), expected(i, j)) << "n " << n << ", m " << m << ", element (" << i << ", " << j << ")";
    }
  }
}

TEST(CovarianceUpdate, LeavesAnExactlySymmetricMatrix) {
  std::mt19937 rng(11);
  Eigen::MatrixXd p = covariance(rng, 100);
  subtract_symmetric(p, random_matrix(rng, 100, 2), random_matrix(rng, 100, 2));
  EXPECT_EQ(p, p.transpose());
}
