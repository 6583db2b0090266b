#pragma once
// Chi-square bounds for the gates that test several measurements at once.

#include <cmath>

namespace wallslam::filters {

// The chi-square value at 99.9 % for `dof` degrees of freedom
// (Wilson-Hilferty; within 1 % of the table from 2 dof on).
inline double chi2_999(int dof) {
  const double k = dof, z = 3.0902;
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1 - a + z * std::sqrt(a), 3);
}

}  // namespace wallslam::filters
