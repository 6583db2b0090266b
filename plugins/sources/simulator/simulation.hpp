#pragma once
// The simulated robot on its site: a skid-steer base on the terrain, driven
// by velocity commands, and its sensors (odometry, inertial unit, tilted
// laser, sonar ring, ground truth), each on its own clock, with the faults
// users ask for. Time advances in fixed physics steps; sensor events fall on
// step boundaries, so the same seed gives the same stream.

#include <cstdint>
#include <deque>
#include <functional>
#include <utility>
#include <vector>

#include "scene.hpp"
#include "terrain.hpp"
#include "wallslam/messages.hpp"
#include "wallslam/random.hpp"
#include "wallslam/robot.hpp"
#include "sim_world.hpp"

namespace wallslam::sim {

namespace msgs = core::msgs;

struct FaultOptions {
  double laser_dropout = 0;    // probability a scan is lost
  double laser_nan = 0;        // probability a beam reads NaN
  double laser_inf = 0;        // probability a beam reads +inf
  std::vector<std::pair<double, double>> imu_outages;  // [t0, t1) s without IMU samples
  double stamp_jitter = 0;     // s, 1-sigma noise added to every timestamp
  double stamp_backwards = 0;  // probability a message is stamped 50 ms before the previous one
  double encoder_glitch = 0;   // probability an odometry reading jumps by up to 0.5 m
};

struct SimulationOptions {
  FaultOptions faults;
  double physics_dt = 0.005;  // s
  double status_period = 1.0; // s
  double collision_clearance = 0.1;  // m: lower obstacles are driven over
};

struct BaseState {
  double x = 0, y = 0, yaw = 0;  // true pose on the ground
  double v = 0, w = 0;           // actual speed along the surface, turn rate
  Attitude attitude;
};

// What the sensors emit, as the bus messages.
struct SensorSink {
  std::function<void(const msgs::laser_scan_t&)> scan;
  std::function<void(const msgs::odometry_t&)> odometry;
  std::function<void(const msgs::imu_t&)> imu;
  std::function<void(const msgs::sonar_ring_t&)> sonar;
  std::function<void(const msgs::ground_truth_t&)> ground_truth;
  std::function<void(const msgs::sim_status_t&)> status;
  // The moment a scan is taken (before its latency), with the true state.
  std::function<void(int64_t utime, const BaseState&)> scan_taken;
};


struct SimulationStats {
  int collisions = 0;
  bool in_contact = false;
  double distance = 0;    // m driven (horizontal)
  double stuck_time = 0;  // s commanded to move but not moving
  int no_go_entries = 0;
  int scans = 0, scans_dropped = 0, imu_samples = 0, odometry_samples = 0;
};

class Simulation {
 public:
  Simulation(const World& world, const core::RobotModel& robot, SimulationOptions options, uint64_t seed);

  // Sim time, microseconds since the start, and as a bus utime.
  int64_t now_us() const { return now_us_; }
  int64_t utime(int64_t t_us) const;
  // Time of the next sensor event.
  int64_t next_event_us() const;
  // Advances to the next sensor event and emits what is due there.
  void step(const SensorSink& out);
  // Runs on (sensors included) until the scans in transit are delivered.
  void flush(const SensorSink& out);

  void set_command(double v, double w);
  const BaseState& base() const { return base_; }
  geometry::Pose2 pose() const { return {base_.x, base_.y, base_.yaw}; }
  const SimulationStats& stats() const { return stats_; }
  const Scene& scene() const { return scene_; }
  const Terrain& terrain() const { return terrain_; }
  const core::RobotModel& robot() const { return robot_; }

  // One laser scan from the current pose, without noise or faults (tests).
  msgs::laser_scan_t ideal_scan() const;
  // What each beam of a noiseless scan from `state` hits (evaluation).
  std::vector<RayHit> ideal_hits(const BaseState& state) const;

 private:
  struct Clock {
    int64_t period_us;
    int64_t next_us;
  };

  void physics_step();
  void emit_due(const SensorSink& out);
  msgs::laser_scan_t take_scan(bool noisy);
  msgs::imu_t take_imu();
  msgs::sonar_ring_t take_sonar();
  msgs::odometry_t take_odometry();
  msgs::ground_truth_t take_ground_truth() const;
  int64_t stamp(int64_t t_us);  // jitter and backward steps
  Polygon footprint(double x, double y, double yaw) const;
  Eigen::Matrix3d rotation() const;
  bool imu_out(double t) const;

  const World& world_;
  core::RobotModel robot_;
  SimulationOptions options_;
  Terrain terrain_;
  Scene scene_;
  core::Rng rng_laser_, rng_sonar_, rng_imu_, rng_odometry_, rng_faults_, rng_through_;

  int64_t now_us_ = 0, dt_us_;
  Clock odometry_clock_, imu_clock_, laser_clock_, sonar_clock_, status_clock_;
  std::deque<std::pair<int64_t, msgs::laser_scan_t>> in_transit_;  // delivery time, scan
  int64_t last_stamp_ = 0;

  BaseState base_;
  double cmd_v_ = 0, cmd_w_ = 0;
  SimulationStats stats_;
  bool in_no_go_ = false;
  double last_contact_s_ = -1e9;
  bool flushing_ = false;

  // Odometry as the encoders see it.
  double odo_x_ = 0, odo_y_ = 0, odo_theta_ = 0, odo_v_ = 0, odo_w_ = 0;
  double turn_slip_factor_ = 0;  // random part of the slip of the current turn
  int turn_sign_ = 0;
  int32_t odometry_seq_ = 0, imu_seq_ = 0, scan_seq_ = 0;

  // Inertial unit.
  Eigen::Vector3d gyro_bias_;
  Eigen::Matrix3d imu_last_rotation_;
  double imu_pitch_ = 0, imu_roll_ = 0;  // its gravity-corrected attitude estimate
  double last_pitch_ = 0, last_roll_ = 0;
  double accel_forward_ = 0;
};

}  // namespace wallslam::sim
