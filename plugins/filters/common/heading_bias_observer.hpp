#pragma once
// A slow estimate of the heading-rate bias that dead reckoning leaves in
// its turns (a gyro's constant bias: a fibre-optic gyro's 10 deg/h is
// 0.5 deg in three minutes), learned from the heading corrections the map
// makes. Where walls are in view the filter turns the heading back by about
// bias * dt every scan; the observer integrates those corrections and the
// SLAM node takes its estimate off each motion's turn before predicting,
// so that the heading holds where no wall is in view (open ground, a laser
// plane tilted past the buildings). Integral action: it settles where the
// corrections average zero, whatever the filter's gain.
//
//   turn used  = dtheta - (1 - w) b dt        (w: the odometry's share of the turn)
//   after scan:  b += -(1 - w) clamp(correction, +-c) / time_constant
//
// The clamp (c = max_rate * dt) keeps a loop closure's one large correction
// (old error, not the present bias) from moving the estimate much.

#include <algorithm>

namespace wallslam::filters {

struct HeadingBiasOptions {
  double time_constant = 150;  // s; 0: off
  double max_rate_deg_s = 0.02;  // corrections clamped to this times the scan interval
};

class HeadingBiasObserver {
 public:
  explicit HeadingBiasObserver(HeadingBiasOptions o = {});

  bool enabled() const { return o_.time_constant > 0; }
  // The motion's turn without the estimated bias, over `dt` seconds of which
  // the inertial share is 1 - `odometry_weight`.
  double corrected_turn(double dtheta, double dt, double odometry_weight) const;
  // The heading correction the scan's measurements made (after minus
  // before them), for the same interval.
  void observe(double correction, double dt, double odometry_weight);
  double bias() const { return bias_; }  // rad/s

 private:
  HeadingBiasOptions o_;
  double max_rate_;  // rad/s
  double bias_ = 0;
};

}  // namespace wallslam::filters
