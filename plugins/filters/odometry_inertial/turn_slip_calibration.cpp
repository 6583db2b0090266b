#include "turn_slip_calibration.hpp"

#include <Eigen/Cholesky>

namespace wallslam::filters {

namespace {
constexpr double kPrior = 1e-6;  // information on each coefficient being 0, so an unexcited one stays there
}

Eigen::Vector3d TurnSlipCalibration::regressors(double dtheta, double dt, double pitch) const {
  const double rate = dt > 0 ? std::abs(dtheta) / dt : 0;
  return dtheta * Eigen::Vector3d(1, rate, std::abs(pitch));
}

void TurnSlipCalibration::add(double dtheta_odometry, double dtheta_inertial, double dt, double pitch) {
  const double rate = dt > 0 ? std::abs(dtheta_inertial) / dt : 0;
  const int sign = rate < options_.min_rate ? 0 : (dtheta_inertial > 0 ? 1 : -1);
  if (sign != turn_sign_) close_turn();
  turn_sign_ = sign;
  if (sign == 0) return;
  const Eigen::Vector3d x = regressors(dtheta_inertial, dt, pitch);
  const double excess = dtheta_odometry - dtheta_inertial;
  turn_information_ += x * x.transpose();
  turn_projection_ += x * excess;
  turn_regressors_ += x;
  turn_excess_ += excess;
  turn_radians_ += std::abs(dtheta_inertial);
}

void TurnSlipCalibration::close_turn() {
  if (turn_radians_ > 0) {
    // Its residual against the turns before it (once they are enough to
    // predict one), then it joins them.
    const double forget = std::exp2(-turn_radians_ / options_.half_life_rad);
    if (ready()) {
      const double residual = turn_excess_ - turn_regressors_.dot(slip());
      squared_turn_residuals_ = forget * squared_turn_residuals_ + residual * residual;
      turn_radians_total_ = forget * turn_radians_total_ + turn_radians_;
      ++residual_turns_;
    }
    information_ = forget * information_ + turn_information_;
    projection_ = forget * projection_ + turn_projection_;
    turned_ = forget * turned_ + turn_radians_;
    ++turns_;
  }
  turn_information_.setZero();
  turn_projection_.setZero();
  turn_regressors_.setZero();
  turn_excess_ = turn_radians_ = 0;
}

Eigen::Vector3d TurnSlipCalibration::slip() const {
  const double prior = kPrior + options_.prior_information;
  const Eigen::Matrix3d a = information_ + prior * Eigen::Matrix3d::Identity();
  return a.ldlt().solve(projection_ + options_.prior_information * options_.prior_slip);
}

double TurnSlipCalibration::corrected(double dtheta_odometry, double dt, double pitch) const {
  // |o| = |d| (1 + s + b |pitch|) + (k / dt) |d|^2: the root with |d| >= 0.
  const Eigen::Vector3d c = slip();
  const double a = dt > 0 ? c(1) / dt : 0, b = 1 + c(0) + c(2) * std::abs(pitch), o = std::abs(dtheta_odometry);
  if (b <= 0.2) return dtheta_odometry;  // a fit that makes no sense: leave the turn alone
  const double d = std::abs(a) < 1e-9 ? o / b : (-b + std::sqrt(std::max(0.0, b * b + 4 * a * o))) / (2 * a);
  return std::copysign(std::max(0.0, d), dtheta_odometry);
}

double TurnSlipCalibration::variance_per_rad() const {
  return turn_radians_total_ > 0 ? squared_turn_residuals_ / turn_radians_total_ : 0.0;
}

}  // namespace wallslam::filters
