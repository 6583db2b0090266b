#include "dead_reckoning_parameters.hpp"

namespace wallslam::filters {

const core::ParamTable<DeadReckoningOptions>& dead_reckoning_params() {
  using O = DeadReckoningOptions;
  static const auto table =
      core::ParamTable<O>()
          .choice("mode", &O::mode,
                  {{"fused", HeadingSource::Fused},
                   {"odometry_only", HeadingSource::OdometryOnly},
                   {"inertial_heading", HeadingSource::InertialHeading}},
                  "Heading source: weighted fusion, odometry only, or the inertial heading only")
          .add("lowpass_a", &O::lowpass_a, "", "Low-pass weight a of the angular rates")
          .range(0, 0.99)
          .add("delay_samples", &O::delay_samples, "samples", "Filtered rate stamped this many IMU samples earlier")
          .range(0, 10)
          .add("step_sigma_xy", &O::step_sigma_xy, "m",
               "Translation noise (1 sigma, x and y) of every increment, moving or not")
          .range(0, 10)
          .add("step_sigma_theta_deg", &O::step_sigma_theta_deg, "deg",
               "Heading noise (1 sigma) of every increment, moving or not")
          .range(0, 90)
          .add("slope_correction", &O::slope_correction, "",
               "Project odometry onto the horizontal and its turns onto the vertical with pitch/roll")
          .add("off_arc_motion", &O::off_arc_motion, "",
               "Also move by what the odometry reports beyond an arc (sideways steps): for odometry that is a pose "
               "sequence of another estimator (logs), not for wheel encoders, which cannot see sideways motion")
          .add("imu_timeout", &O::imu_timeout, "s", "No IMU sample for this long is an outage")
          .range(0.01, 3600)
          .add("max_wait", &O::max_wait, "s", "How long a scan waits for later samples before it is extrapolated")
          .range(0, 60)
          .add("odometry_gap", &O::odometry_gap, "s", "Longer gaps between odometry readings are flagged")
          .range(0.01, 3600)
          .add("glitch_speed_factor", &O::glitch_speed_factor, "",
               "An odometry reading that moved more than this times the robot's max_speed (or its own reported "
               "speed, if higher) since the last, plus 5 cm, is an encoder glitch: its jump is taken out (0: off). Needs "
               "the base's real top speed (a robot profile): off by default, because logs of other bases burst "
               "readings after logging gaps, and their real steps look like jumps")
          .range(0, 100)
          .add("turn_calibration", &O::turn_calibration, "",
               "Learn the odometry's turn slip (against turn rate and incline) from the gyro, and in an IMU outage "
               "take it out of the odometry's turns and use the variance it left")
          .add("turn_slip_prior_from_robot", &O::turn_slip_prior_from_robot, "",
               "Start that fit from the robot profile's odometry turn_slip and incline_slip (worth about one turn of "
               "data), so that an outage before the first turns is bridged too. Needs the base's real profile: off "
               "by default")
          .add("initial_pose", &O::initial_pose, "m, m, rad", "Start of the published pose")
          .size(3)
          .range(-1e7, 1e7)
          .add("calibration_file", &O::calibration_file, "",
               "If set, write per-scan increments and their errors against the ground truth (CSV, output folder)");
  return table;
}

const core::ParamTable<HeadingNoise>& heading_noise_params() {
  using N = HeadingNoise;
  static const auto table =
      core::ParamTable<N>()
          .add("inertial_c0", &N::inertial_c0, "rad^2", "Inertial heading variance: constant term")
          .range(0, 10)
          .add("inertial_c1", &N::inertial_c1, "rad^2/s", "Inertial heading variance per second")
          .range(0, 10)
          .add("odometry_per_m", &N::odometry_per_m, "rad^2/m", "Odometry heading variance per metre driven")
          .range(0, 10)
          .add("turn_sharp", &N::turn_sharp, "rad",
               "Odometry heading variance per radian turned at radius <= radius_sharp")
          .range(0, 100)
          .add("turn_straight", &N::turn_straight, "rad",
               "Odometry heading variance per radian turned at radius >= radius_straight")
          .range(0, 100)
          .add("radius_sharp", &N::radius_sharp, "m", "Turning radius below which odometry heading is nearly useless")
          .range(1e-3, 1000)
          .add("radius_straight", &N::radius_straight, "m", "Turning radius above which odometry heading is trusted")
          .range(1e-3, 1e4)
          .add("distance_per_m", &N::distance_per_m, "m^2/m", "Variance of the odometry distance per metre")
          .range(0, 10)
          .add("lateral_per_m", &N::lateral_per_m, "m^2/m", "Variance of sideways slip per metre")
          .range(0, 10)
          .add("distance_per_reading", &N::distance_per_reading, "m^2/m^2",
               "Variance of each odometry reading's distance per squared metre of its step (errors drawn per "
               "reading: a log with few readings between scans gets more per scan)")
          .range(0, 10)
          .add("lateral_per_reading", &N::lateral_per_reading, "m^2/m^2",
               "Sideways variance of each reading per squared metre of its step")
          .range(0, 10)
          .add("turn_per_reading", &N::turn_per_reading, "rad^2/rad^2",
               "Heading variance of each reading per squared radian of its turn")
          .range(0, 10)
          .add("heading_per_reading", &N::heading_per_reading, "rad^2/m^2",
               "Heading variance of each reading per squared metre of its step")
          .range(0, 10);
  return table;
}

}  // namespace wallslam::filters
