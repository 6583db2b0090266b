#pragma once
// The dead reckoning's parameters, each declared once and bound to the
// field of the options struct that holds its default: the node's own
// (DeadReckoningOptions) and the noise model (HeadingNoise).

#include <string>
#include <vector>

#include "heading_fusion.hpp"
#include "wallslam/param_table.hpp"

namespace wallslam::filters {

enum class HeadingSource { Fused, OdometryOnly, InertialHeading };

struct DeadReckoningOptions {
  HeadingSource mode = HeadingSource::Fused;
  double lowpass_a = 0.6;
  int delay_samples = 2;
  double step_sigma_xy = 0;         // m
  double step_sigma_theta_deg = 0;
  bool slope_correction = true;
  bool off_arc_motion = false;
  double imu_timeout = 0.3;         // s
  double max_wait = 0.5;            // s
  double odometry_gap = 0.3;        // s
  double glitch_speed_factor = 0;   // see encoder_glitch_filter.hpp; 0: off
  bool turn_calibration = true;     // see turn_slip_calibration.hpp
  bool turn_slip_prior_from_robot = false;  // start it from the robot profile's turn and incline slip
  std::vector<double> initial_pose{0, 0, 0};  // m, m, rad
  std::string calibration_file;     // empty: none
};

const core::ParamTable<DeadReckoningOptions>& dead_reckoning_params();
const core::ParamTable<HeadingNoise>& heading_noise_params();

}  // namespace wallslam::filters
