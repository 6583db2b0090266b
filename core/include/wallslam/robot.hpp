#pragma once
// The robot description shared by the simulator, the dead reckoning and the
// explorers: base geometry and limits, and every sensor with its mounting and
// noise. Loaded from share/robots/*.yaml; unknown keys are errors.

#include <string>

#include "wallslam/config.hpp"

namespace wallslam::core {

// A sensor's mounting on the robot base.
struct MountPose {
  double x = 0, y = 0, z = 0;  // m
  double yaw = 0;              // rad
};

struct BaseModel {
  double length = 1.05;          // m, footprint along x
  double width = 0.80;           // m, footprint along y
  double track_width = 0.62;     // m, between left and right wheels
  double wheel_base = 0.55;      // m, between front and rear axles
  double max_speed = 1.0;        // m/s
  double max_turn_rate = 1.0;    // rad/s
  double max_accel = 0.8;        // m/s^2
  double max_turn_accel = 2.0;   // rad/s^2
};

// Skid-steer wheel odometry and how it goes wrong.
struct OdometryModel {
  double rate_hz = 20;
  double distance_noise = 0.02;      // 1-sigma fraction of distance travelled
  double turn_slip = 0.30;           // fraction of the turn the encoders over-report per rad/s
  double turn_slip_noise = 0.30;     // 1-sigma random part of that fraction
  double incline_slip = 0.5;         // extra turn slip per rad of incline
  double slide_slope = 0.26;         // rad; side slope above which the base slides downhill
  double slide_rate = 0.3;           // m/s of downhill slide per rad of slope above threshold
  double straight_heading_noise = 0.002;  // rad/sqrt(m) heading random walk when straight
};

struct LaserModel {
  MountPose mount{0.35, 0.0, 0.55, 0.0};
  int beams = 181;
  double fov = 3.14159265358979323846;  // rad
  double rate_hz = 5;
  double range_min = 0.1;      // m
  double range_max = 40.0;     // m
  double range_noise = 0.01;   // m, 1-sigma
  double latency = 0.2;        // s from acquisition to delivery
};

struct ImuModel {
  double period = 0.035;          // s between samples
  double gyro_noise = 0.002;      // rad/s 1-sigma white noise per sample
  double gyro_bias = 0.0005;      // rad/s 1-sigma of the constant bias per axis
  double tilt_noise = 0.002;      // rad 1-sigma of reported pitch/roll
  double erection_rate = 0.0029088820866572;  // rad/s (10 deg/min): drift correction
  double tilt_drift = 0.0005;     // rad/s of gyro-integrated tilt drift before correction
};

struct SonarModel {
  int count = 12;
  double cone = 0.52359877559829887;  // rad (30 deg) full opening
  double range_max = 6.0;     // m
  double rate_hz = 10;
  double mount_height = 0.35; // m above ground
  double range_noise = 0.03;  // m, 1-sigma
};

struct RobotModel {
  std::string name = "artv2";
  BaseModel base;
  OdometryModel odometry;
  LaserModel laser;
  ImuModel imu;
  SonarModel sonar;

  // Reads a robot description; absent keys keep the defaults above, unknown
  // keys and bad values are InputErrors naming file:line.
  static RobotModel from_config(const ConfigNode& node);
  // Position (m) and yaw (rad) of sonar `i` on the base: evenly spaced on the
  // footprint's outline, the first looking forward.
  MountPose sonar_mount(int i) const;
};

}  // namespace wallslam::core
