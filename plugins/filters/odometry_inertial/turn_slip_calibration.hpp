#pragma once
// The odometry's turn error, learned from the gyro while there is one and
// used when there is not (an IMU outage).
//
// A skid-steered base over-reports its turns: the wheels slip sideways, more
// at higher turn rates and on inclines. While the inertial heading is there,
// each scan interval gives a pair (odometry turn, inertial turn); the
// odometry's turn is modelled as the true one times (1 + s + k |rate| +
// b |pitch|), and s, k, b are fitted by exponentially forgotten least
// squares, from a prior (the robot profile's slip, when the pipeline says
// so) or from nothing. In an outage the odometry's turn is divided by that
// factor.
//
// The variance of what is left is measured too, at the scale it matters:
// a turn's slip is one draw for the whole turn, so its errors do not average
// out scan by scan. A turn (a run of intervals turning the same way) joins
// the fit when it ends, after its residual against the fit of the turns
// before it has been taken; the variance per radian is the sum of squared
// turn residuals over the radians turned.

#include <Eigen/Core>
#include <cmath>
#include <optional>

namespace wallslam::filters {

struct TurnSlipOptions {
  double half_life_rad = 30;  // turning after which an old interval counts half
  double min_turn_rad = 2;    // turning needed (with the gyro) before the fit is used
  double min_rate = 0.05;     // rad/s: slower is driving straight
  Eigen::Vector3d prior_slip = Eigen::Vector3d::Zero();  // s, k, b before any turn is seen
  double prior_information = 0;  // its weight (0: no prior; the fit needs min_turn_rad first)
};

class TurnSlipCalibration {
 public:
  explicit TurnSlipCalibration(TurnSlipOptions options = {}) : options_(options) {}

  // One interval with both headings: the odometry's and the gyro's turn (rad)
  // over `dt` s, at `pitch` rad.
  void add(double dtheta_odometry, double dtheta_inertial, double dt, double pitch);

  // Enough turning seen to correct an outage's turns.
  bool ready() const { return options_.prior_information > 0 || turned_ >= options_.min_turn_rad; }

  // The odometry's turn with the fitted slip taken out.
  double corrected(double dtheta_odometry, double dt, double pitch) const;

  // Variance of a corrected turn of |dtheta| rad (rad^2), once measured over
  // a few whole turns.
  std::optional<double> variance(double dtheta) const {
    if (residual_turns_ < 2) return std::nullopt;
    return variance_per_rad() * std::abs(dtheta);
  }
  double variance_per_rad() const;

  Eigen::Vector3d slip() const;  // s, k, b
  int turns() const { return turns_; }

 private:
  Eigen::Vector3d regressors(double dtheta, double dt, double pitch) const;
  void close_turn();

  TurnSlipOptions options_;
  Eigen::Matrix3d information_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d projection_ = Eigen::Vector3d::Zero();
  double turned_ = 0;  // radians turned with the gyro (forgotten like the fit)
  // The turn in progress: its direction, its sums for the fit, and for its
  // residual the sums of the regressors and of the odometry's excess turn.
  int turn_sign_ = 0;
  Eigen::Matrix3d turn_information_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d turn_projection_ = Eigen::Vector3d::Zero(), turn_regressors_ = Eigen::Vector3d::Zero();
  double turn_excess_ = 0, turn_radians_ = 0;
  double squared_turn_residuals_ = 0, turn_radians_total_ = 0;
  int turns_ = 0, residual_turns_ = 0;  // turns seen; of them, predicted by the fit before them
};

}  // namespace wallslam::filters
