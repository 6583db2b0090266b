#pragma once
// The variance models and the fusion of the odometry and inertial heading
// increments (paper §IV, ALGORITHMS §4).
//
//   inertial:  A_i = c0 + c1 t                      (t: time since the last update)
//   odometry:  A_o = h s + f(r) |dtheta|            (r = s / |dtheta|, the turning radius)
//              f(r) = f_sharp for r <= r_sharp, f_straight for r >= r_straight,
//              log-linear in between: huge for sharp skid-steer turns
//   distance:  var(s) = k_s |s|
//   fusion:    w = A_i / (A_i + A_o),  dtheta = w dtheta_o + (1 - w) dtheta_i
//              var(dtheta) = w^2 A_o + (1 - w)^2 A_i
// The last is the increment's own variance; the paper's eq. 13 adds the
// shared posterior (sigma^2_post, 100 % correlated between the two) to it:
//   w^2 (post + A_o) + (1 - w)^2 (post + A_i) + 2 w (1 - w) post = post + w^2 A_o + (1 - w)^2 A_i.

namespace wallslam::filters {

// The dead reckoning's heading and distance noise; every field is a
// parameter of odometry_inertial (dead_reckoning_parameters.cpp), and these
// defaults are the pipelines' (the simulated skid-steer robot and its gyro).
struct HeadingNoise {
  double inertial_c0 = 3.45e-8;    // rad^2
  double inertial_c1 = 4.95e-8;    // rad^2 / s
  double odometry_per_m = 4.0e-6;  // rad^2 / m   (h)
  double turn_sharp = 5.0e-3;      // rad          (f at small radii)
  double turn_straight = 1.0e-5;   // rad          (f at large radii)
  double radius_sharp = 0.5;       // m
  double radius_straight = 20.0;   // m
  double distance_per_m = 4.0e-4;  // m^2 / m     (k_s)
  double lateral_per_m = 1.0e-4;   // m^2 / m     (sideways slip)
  // Odometry whose every reading is off by a share of its own step (one
  // draw per reading, as `import-carmen --odometry-noise` adds): variance
  // per squared metre (or radian) of each reading's step. A log with one
  // reading per scan then carries its whole error per scan; one with ten
  // readings between scans a tenth of it. 0: off (the simulator's robot).
  double distance_per_reading = 0;  // m^2 / m^2
  double lateral_per_reading = 0;   // m^2 / m^2
  double turn_per_reading = 0;      // rad^2 / rad^2
  double heading_per_reading = 0;   // rad^2 / m^2 (the turn's error per metre of a reading's step)
};

double inertial_variance(const HeadingNoise& n, double dt);
double turn_coefficient(const HeadingNoise& n, double radius);
double odometry_heading_variance(const HeadingNoise& n, double distance, double dtheta);

struct FusedHeading {
  double dtheta = 0;
  double variance = 0;
  double odometry_weight = 1;  // w
};

FusedHeading fuse_heading(double dtheta_odometry, double var_odometry, double dtheta_inertial,
                          double var_inertial);

}  // namespace wallslam::filters
