#include "simulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "wallslam/clock.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/tilt.hpp"

namespace wallslam::sim {

namespace {

constexpr double kGravity = 9.81;

int64_t quantize(double seconds, int64_t dt_us) {
  const int64_t us = static_cast<int64_t>(std::llround(seconds * 1e6));
  return std::max<int64_t>(dt_us, (us + dt_us / 2) / dt_us * dt_us);
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

}  // namespace

Simulation::Simulation(const World& world, const core::RobotModel& robot, SimulationOptions options,
                       uint64_t seed)
    : world_(world),
      robot_(robot),
      options_(std::move(options)),
      terrain_(world),
      scene_(world, terrain_),
      rng_laser_(core::derive_seed(seed, "laser")),
      rng_sonar_(core::derive_seed(seed, "sonar")),
      rng_imu_(core::derive_seed(seed, "imu")),
      rng_odometry_(core::derive_seed(seed, "odometry")),
      rng_faults_(core::derive_seed(seed, "faults")),
      rng_through_(core::derive_seed(seed, "see_through")) {
  dt_us_ = quantize(options_.physics_dt, 1);
  odometry_clock_ = {quantize(1.0 / robot_.odometry.rate_hz, dt_us_), 0};
  imu_clock_ = {quantize(robot_.imu.period, dt_us_), 0};
  laser_clock_ = {quantize(1.0 / robot_.laser.rate_hz, dt_us_), 0};
  const bool sonar = robot_.sonar.count > 0;
  sonar_clock_ = {sonar ? quantize(1.0 / robot_.sonar.rate_hz, dt_us_) : 0,
                  sonar ? 0 : std::numeric_limits<int64_t>::max()};
  status_clock_ = {quantize(options_.status_period, dt_us_), quantize(options_.status_period, dt_us_)};

  base_.x = world.start.x;
  base_.y = world.start.y;
  base_.yaw = world.start.theta;
  base_.attitude = terrain_.attitude(base_.x, base_.y, base_.yaw, robot_.base.wheel_base, robot_.base.track_width);
  last_pitch_ = imu_pitch_ = base_.attitude.pitch;
  last_roll_ = imu_roll_ = base_.attitude.roll;
  gyro_bias_ = Eigen::Vector3d(rng_imu_.normal(0, robot_.imu.gyro_bias), rng_imu_.normal(0, robot_.imu.gyro_bias),
                               rng_imu_.normal(0, robot_.imu.gyro_bias));
  imu_last_rotation_ = rotation();
}

int64_t Simulation::utime(int64_t t_us) const { return core::kSimulationEpochUtime + t_us; }

int64_t Simulation::next_event_us() const {
  int64_t t = std::min({odometry_clock_.next_us, imu_clock_.next_us, laser_clock_.next_us, sonar_clock_.next_us,
                        status_clock_.next_us});
  if (!in_transit_.empty()) t = std::min(t, in_transit_.front().first);
  return t;
}

void Simulation::set_command(double v, double w) {
  cmd_v_ = std::clamp(v, -robot_.base.max_speed, robot_.base.max_speed);
  cmd_w_ = std::clamp(w, -robot_.base.max_turn_rate, robot_.base.max_turn_rate);
}

Eigen::Matrix3d Simulation::rotation() const {
  return geometry::rotation_zyx(base_.yaw, base_.attitude.pitch, base_.attitude.roll);
}

Polygon Simulation::footprint(double x, double y, double yaw) const {
  Box b;
  b.center = {x, y};
  b.yaw = yaw;
  b.length = robot_.base.length;
  b.width = robot_.base.width;
  return b.outline();
}

bool Simulation::imu_out(double t) const {
  for (const auto& [t0, t1] : options_.faults.imu_outages)
    if (t >= t0 && t < t1) return true;
  return false;
}

void Simulation::physics_step() {
  const double dt = dt_us_ * 1e-6;
  const auto& b = robot_.base;
  const auto& o = robot_.odometry;
  // Velocities follow the command within the acceleration limits.
  const double dv = std::clamp(cmd_v_ - base_.v, -b.max_accel * dt, b.max_accel * dt);
  const double dw = std::clamp(cmd_w_ - base_.w, -b.max_turn_accel * dt, b.max_turn_accel * dt);
  base_.v += dv;
  base_.w += dw;
  accel_forward_ = dv / dt;

  const Eigen::Vector2d grad = terrain_.gradient(base_.x, base_.y);
  const Eigen::Vector2d heading(std::cos(base_.yaw), std::sin(base_.yaw));
  const double incline = std::atan(grad.dot(heading));
  const double slope = std::atan(grad.norm());
  Eigen::Vector2d slide(0, 0);
  const bool moving = std::abs(base_.v) > 0.05 || std::abs(base_.w) > 0.1;
  if (moving && slope > o.slide_slope && grad.norm() > 1e-9)
    slide = -grad.normalized() * o.slide_rate * (slope - o.slide_slope);

  const double v_horizontal = base_.v * std::cos(base_.attitude.pitch);
  const double nx = base_.x + dt * (v_horizontal * heading.x() + slide.x());
  const double ny = base_.y + dt * (v_horizontal * heading.y() + slide.y());
  // The base turns about its own vertical (the ground's normal); its
  // heading changes by w cos(roll) / cos(pitch).
  const double heading_rate = base_.w * std::cos(base_.attitude.roll) / std::cos(base_.attitude.pitch);
  const double nyaw = geometry::wrap_angle(base_.yaw + heading_rate * dt);
  const double t = now_us_ * 1e-6;
  const bool blocked = scene_.collides(footprint(nx, ny, nyaw), t, options_.collision_clearance);
  double moved = 0, turned = 0;
  if (blocked) {
    // One collision per contact episode: touching again within a second of
    // the last touch is the same episode.
    if (t - last_contact_s_ > 1.0) ++stats_.collisions;
    last_contact_s_ = t;
    stats_.in_contact = true;
    base_.v = 0;
    base_.w = 0;
  } else {
    stats_.in_contact = false;
    moved = std::hypot(nx - base_.x, ny - base_.y);
    turned = geometry::angle_diff(nyaw, base_.yaw);
    base_.x = nx;
    base_.y = ny;
    base_.yaw = nyaw;
  }
  stats_.distance += moved;
  if ((std::abs(cmd_v_) > 0.05 || std::abs(cmd_w_) > 0.1) && moved < 0.01 * dt && std::abs(turned) < 0.02 * dt)
    stats_.stuck_time += dt;
  base_.attitude = terrain_.attitude(base_.x, base_.y, base_.yaw, b.wheel_base, b.track_width);

  bool in_no_go = false;
  for (const auto& p : world_.no_go) in_no_go = in_no_go || geometry::point_in_polygon({base_.x, base_.y}, p.region);
  if (in_no_go && !in_no_go_) ++stats_.no_go_entries;
  in_no_go_ = in_no_go;

  // The encoders: surface distance with noise; turns over-reported by the
  // skid (worse with turn rate, incline and loose ground). A blocked base
  // spins its wheels.
  const double ds = blocked ? 0.5 * cmd_v_ * dt : base_.v * dt;
  const double ds_enc = ds + o.distance_noise * std::sqrt(std::abs(ds)) * rng_odometry_.normal();
  const int sign = std::abs(base_.w) > 0.05 ? (base_.w > 0 ? 1 : -1) : 0;
  if (sign != 0 && sign != turn_sign_) turn_slip_factor_ = rng_odometry_.normal();
  turn_sign_ = sign;
  double surface = 1.0;
  for (const auto& s : world_.surfaces)
    if (geometry::point_in_polygon({base_.x, base_.y}, s.region)) surface = s.turn_slip_scale;
  const double slip = (o.turn_slip * std::abs(base_.w) + o.incline_slip * std::abs(incline)) * surface *
                      std::max(0.0, 1.0 + o.turn_slip_noise * turn_slip_factor_);
  // What the wheels turned about the body's vertical (not the heading change).
  const double dtheta_true = blocked ? 0.5 * cmd_w_ * dt : base_.w * dt;
  const double dtheta_enc =
      dtheta_true * (1 + slip) + o.straight_heading_noise * std::sqrt(std::abs(ds)) * rng_odometry_.normal();
  odo_x_ += ds_enc * std::cos(odo_theta_ + dtheta_enc / 2);
  odo_y_ += ds_enc * std::sin(odo_theta_ + dtheta_enc / 2);
  odo_theta_ = geometry::wrap_angle(odo_theta_ + dtheta_enc);
  odo_v_ = ds_enc / dt;
  odo_w_ = dtheta_enc / dt;

  // The inertial unit's attitude: gyro-integrated (with bias and drift),
  // pulled towards the accelerometers' vertical at the erection rate.
  const auto& imu = robot_.imu;
  imu_pitch_ += (base_.attitude.pitch - last_pitch_) + (gyro_bias_.y() + imu.tilt_drift) * dt;
  imu_roll_ += (base_.attitude.roll - last_roll_) + (gyro_bias_.x() + imu.tilt_drift) * dt;
  last_pitch_ = base_.attitude.pitch;
  last_roll_ = base_.attitude.roll;
  const Eigen::Vector3d f = rotation().transpose() * Eigen::Vector3d(0, 0, kGravity) +
                            Eigen::Vector3d(accel_forward_, base_.v * base_.w, 0);
  const double pitch_acc = std::atan2(-f.x(), f.z());
  const double roll_acc = std::atan2(f.y(), f.z());
  const double max_step = imu.erection_rate * dt;
  imu_pitch_ += std::clamp(pitch_acc - imu_pitch_, -max_step, max_step);
  imu_roll_ += std::clamp(roll_acc - imu_roll_, -max_step, max_step);
}

int64_t Simulation::stamp(int64_t t_us) {
  int64_t u = utime(t_us);
  const auto& f = options_.faults;
  if (f.stamp_jitter > 0) u += static_cast<int64_t>(std::llround(rng_faults_.normal(0, f.stamp_jitter) * 1e6));
  if (f.stamp_backwards > 0 && last_stamp_ > 0 && rng_faults_.bernoulli(f.stamp_backwards))
    return last_stamp_ - 50000;
  last_stamp_ = std::max(last_stamp_, u);
  return u;
}

msgs::ground_truth_t Simulation::take_ground_truth() const {
  msgs::ground_truth_t g{};
  g.utime = utime(now_us_);
  g.x = base_.x;
  g.y = base_.y;
  g.z = base_.attitude.z;
  g.roll = base_.attitude.roll;
  g.pitch = base_.attitude.pitch;
  g.yaw = base_.yaw;
  return g;
}

msgs::odometry_t Simulation::take_odometry() {
  if (options_.faults.encoder_glitch > 0 && rng_faults_.bernoulli(options_.faults.encoder_glitch)) {
    const double jump = rng_faults_.uniform(0.1, 0.5);
    odo_x_ += jump * std::cos(odo_theta_);
    odo_y_ += jump * std::sin(odo_theta_);
  }
  msgs::odometry_t m{};
  m.utime = stamp(now_us_);
  m.seq = odometry_seq_++;
  m.x = odo_x_;
  m.y = odo_y_;
  m.theta = odo_theta_;
  m.v = odo_v_;
  m.w = odo_w_;
  ++stats_.odometry_samples;
  return m;
}

msgs::imu_t Simulation::take_imu() {
  const auto& imu = robot_.imu;
  const double period = imu_clock_.period_us * 1e-6;
  const Eigen::Matrix3d r = rotation();
  const Eigen::Vector3d rate = rotation_log(imu_last_rotation_.transpose() * r) / period;
  imu_last_rotation_ = r;
  msgs::imu_t m{};
  m.utime = stamp(now_us_);
  m.seq = imu_seq_++;
  m.roll = imu_roll_ + rng_imu_.normal(0, imu.tilt_noise);
  m.pitch = imu_pitch_ + rng_imu_.normal(0, imu.tilt_noise);
  for (int i = 0; i < 3; ++i) m.gyro[i] = rate[i] + gyro_bias_[i] + rng_imu_.normal(0, imu.gyro_noise);
  const Eigen::Vector3d f = r.transpose() * Eigen::Vector3d(0, 0, kGravity) +
                            Eigen::Vector3d(accel_forward_, base_.v * base_.w, 0);
  for (int i = 0; i < 3; ++i) m.accel[i] = f[i] + rng_imu_.normal(0, 0.05);
  ++stats_.imu_samples;
  return m;
}

msgs::laser_scan_t Simulation::take_scan(bool noisy) {
  const auto& l = robot_.laser;
  const Eigen::Matrix3d r = rotation();
  const Eigen::Vector3d origin =
      Eigen::Vector3d(base_.x, base_.y, base_.attitude.z) + r * Eigen::Vector3d(l.mount.x, l.mount.y, l.mount.z);
  const Eigen::Matrix3d r_laser = r * geometry::rotation_zyx(l.mount.yaw, 0, 0);
  msgs::laser_scan_t m{};
  m.utime = utime(now_us_);
  m.receive_utime = m.utime;
  m.angle_min = static_cast<float>(-l.fov / 2);
  m.angle_increment = static_cast<float>(l.beams > 1 ? l.fov / (l.beams - 1) : 0.0);
  m.range_min = static_cast<float>(l.range_min);
  m.range_max = static_cast<float>(l.range_max);
  m.sensor_pose[0] = l.mount.x;
  m.sensor_pose[1] = l.mount.y;
  m.sensor_pose[2] = l.mount.z;
  m.sensor_pose[3] = l.mount.yaw;
  m.nranges = l.beams;
  m.ranges.resize(static_cast<std::size_t>(l.beams));
  core::Rng ideal_through(1);
  const auto& f = options_.faults;
  for (int i = 0; i < l.beams; ++i) {
    const double bearing = m.angle_min + i * static_cast<double>(m.angle_increment);
    const Eigen::Vector3d d = r_laser * Eigen::Vector3d(std::cos(bearing), std::sin(bearing), 0);
    const RayHit hit = scene_.cast(origin, d, l.range_max, now_us_ * 1e-6, noisy ? rng_through_ : ideal_through);
    double range = hit.kind == HitKind::None ? l.range_max : hit.range;
    if (noisy && hit.kind != HitKind::None)
      range = std::clamp(range + rng_laser_.normal(0, l.range_noise), l.range_min, l.range_max - 1e-3);
    float out = static_cast<float>(range);
    if (noisy && f.laser_nan > 0 && rng_faults_.bernoulli(f.laser_nan)) out = std::numeric_limits<float>::quiet_NaN();
    if (noisy && f.laser_inf > 0 && rng_faults_.bernoulli(f.laser_inf)) out = std::numeric_limits<float>::infinity();
    m.ranges[static_cast<std::size_t>(i)] = out;
  }
  return m;
}

std::vector<RayHit> Simulation::ideal_hits(const BaseState& state) const {
  const auto& l = robot_.laser;
  const Eigen::Matrix3d r = geometry::rotation_zyx(state.yaw, state.attitude.pitch, state.attitude.roll);
  const Eigen::Vector3d origin =
      Eigen::Vector3d(state.x, state.y, state.attitude.z) + r * Eigen::Vector3d(l.mount.x, l.mount.y, l.mount.z);
  const Eigen::Matrix3d r_laser = r * geometry::rotation_zyx(l.mount.yaw, 0, 0);
  const double step = l.beams > 1 ? l.fov / (l.beams - 1) : 0.0;
  core::Rng opaque(1);
  std::vector<RayHit> hits;
  for (int i = 0; i < l.beams; ++i) {
    const double bearing = -l.fov / 2 + i * step;
    const Eigen::Vector3d d = r_laser * Eigen::Vector3d(std::cos(bearing), std::sin(bearing), 0);
    hits.push_back(scene_.cast(origin, d, l.range_max, now_us_ * 1e-6, opaque));
  }
  return hits;
}

msgs::laser_scan_t Simulation::ideal_scan() const {
  // take_scan(false) touches no random stream; keep this const for callers.
  return const_cast<Simulation*>(this)->take_scan(false);
}

msgs::sonar_ring_t Simulation::take_sonar() {
  const auto& s = robot_.sonar;
  const Eigen::Matrix3d r = rotation();
  msgs::sonar_ring_t m{};
  m.utime = stamp(now_us_);
  m.cone_angle = static_cast<float>(s.cone);
  m.range_max = static_cast<float>(s.range_max);
  m.n = s.count;
  for (int i = 0; i < s.count; ++i) {
    const core::MountPose mount = robot_.sonar_mount(i);
    const Eigen::Vector3d origin =
        Eigen::Vector3d(base_.x, base_.y, base_.attitude.z) + r * Eigen::Vector3d(mount.x, mount.y, s.mount_height);
    double best = s.range_max;
    constexpr int kRays = 5;
    for (int k = 0; k < kRays; ++k) {
      const double yaw = mount.yaw + (k / double(kRays - 1) - 0.5) * s.cone;
      const Eigen::Vector3d d = r * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
      const RayHit hit = scene_.cast(origin, d, s.range_max, now_us_ * 1e-6, rng_through_);
      if (hit.kind != HitKind::None) best = std::min(best, hit.range);
    }
    if (best < s.range_max) best = std::clamp(best + rng_sonar_.normal(0, s.range_noise), 0.02, s.range_max - 1e-3);
    m.sensor_x.push_back(static_cast<float>(mount.x));
    m.sensor_y.push_back(static_cast<float>(mount.y));
    m.sensor_yaw.push_back(static_cast<float>(mount.yaw));
    m.ranges.push_back(static_cast<float>(best));
  }
  return m;
}

void Simulation::emit_due(const SensorSink& out) {
  const double t = now_us_ * 1e-6;
  if (odometry_clock_.next_us == now_us_) {
    if (out.ground_truth) out.ground_truth(take_ground_truth());
    msgs::odometry_t odo = take_odometry();
    if (out.odometry) out.odometry(odo);
    odometry_clock_.next_us += odometry_clock_.period_us;
  }
  if (imu_clock_.next_us == now_us_) {
    msgs::imu_t imu = take_imu();  // keeps the unit's state running through outages
    if (!imu_out(t) && out.imu) out.imu(imu);
    imu_clock_.next_us += imu_clock_.period_us;
  }
  if (sonar_clock_.next_us == now_us_) {
    msgs::sonar_ring_t ring = take_sonar();
    if (out.sonar) out.sonar(ring);
    sonar_clock_.next_us += sonar_clock_.period_us;
  }
  if (laser_clock_.next_us == now_us_ && flushing_) laser_clock_.next_us += laser_clock_.period_us;
  if (laser_clock_.next_us == now_us_) {
    msgs::laser_scan_t scan = take_scan(true);
    if (out.scan_taken) out.scan_taken(scan.utime, base_);
    const int64_t delivery = now_us_ + quantize(robot_.laser.latency, dt_us_);
    scan.utime = stamp(now_us_);
    scan.receive_utime = utime(delivery);
    scan.seq = scan_seq_++;
    const bool dropped = options_.faults.laser_dropout > 0 && rng_faults_.bernoulli(options_.faults.laser_dropout);
    if (dropped) ++stats_.scans_dropped;
    else in_transit_.emplace_back(delivery, std::move(scan));
    laser_clock_.next_us += laser_clock_.period_us;
  }
  while (!in_transit_.empty() && in_transit_.front().first == now_us_) {
    if (out.scan) out.scan(in_transit_.front().second);
    ++stats_.scans;
    in_transit_.pop_front();
  }
  if (status_clock_.next_us == now_us_) {
    if (out.status) {
      msgs::sim_status_t s{};
      s.utime = utime(now_us_);
      s.collisions = stats_.collisions;
      s.in_contact = stats_.in_contact;
      s.distance = stats_.distance;
      s.stuck_time = stats_.stuck_time;
      out.status(s);
    }
    status_clock_.next_us += status_clock_.period_us;
  }
}

void Simulation::step(const SensorSink& out) {
  const int64_t target = next_event_us();
  while (now_us_ < target) {
    physics_step();
    now_us_ += dt_us_;
  }
  emit_due(out);
}

void Simulation::flush(const SensorSink& out) {
  // The sensors keep running until the last scan in transit is delivered;
  // no new scan is taken.
  flushing_ = true;
  while (!in_transit_.empty()) step(out);
}

}  // namespace wallslam::sim
