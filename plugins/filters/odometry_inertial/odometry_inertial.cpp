// odometry_inertial: odometry + inertial dead reckoning with pitch and roll
// (see README.md and ALGORITHMS §4-5).

#include <cmath>
#include <deque>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "dead_reckoning_parameters.hpp"
#include "encoder_glitch_filter.hpp"
#include "heading_fusion.hpp"
#include "inertial_integrator.hpp"
#include "motion_model.hpp"
#include "odometry_buffer.hpp"
#include "tilt_buffer.hpp"
#include "turn_slip_calibration.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::filters {

using namespace core;

// The robot profile's turn slip weighs as much as about one turn (eight
// intervals of 0.1 rad) of the gyro's evidence.
constexpr double kTurnSlipPriorInformation = 0.1;

class OdometryInertial : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("odometry_inertial", PluginKind::Filter,
                 "Dead reckoning: odometry and inertial heading fused per scan, with pitch and roll, "
                 "publishing the motion between scans with its covariance");
    dead_reckoning_params().declare(s);
    heading_noise_params().declare(s);
    s.subscribes_port<msgs::odometry_t>("odometry", "Wheel odometry");
    s.subscribes_port<msgs::imu_t>("imu", "Inertial readings", false);
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans (their times are the update times)", false);
    s.subscribes_port<msgs::landmark_observations_t>(
        "landmarks", "Landmark readings: their times are the update times when there is no scan", false);
    s.subscribes_port<msgs::ground_truth_t>("ground_truth", "True poses, for the calibration file", false);
    s.publishes_port<msgs::motion_t>("motion", "Motion since the previous scan, with covariance and tilt");
    s.publishes_port<msgs::pose_t>("pose", "The dead-reckoned pose");
    return s;
  }

  explicit OdometryInertial(NodeContext& ctx)
      : ctx_(ctx),
        motion_pub_(ctx.publisher<msgs::motion_t>("motion")),
        pose_pub_(ctx.publisher<msgs::pose_t>("pose")) {
    const DeadReckoningOptions o = dead_reckoning_params().read(ctx.params());
    noise_ = heading_noise_params().read(ctx.params());
    mode_ = o.mode;
    step_var_xy_ = std::pow(o.step_sigma_xy, 2);
    step_var_theta_ = std::pow(geometry::deg2rad(o.step_sigma_theta_deg), 2);
    slope_correction_ = o.slope_correction;
    off_arc_motion_ = o.off_arc_motion;
    imu_timeout_us_ = static_cast<int64_t>(o.imu_timeout * 1e6);
    max_wait_us_ = static_cast<int64_t>(o.max_wait * 1e6);
    odometry_gap_s_ = o.odometry_gap;
    turn_calibration_ = o.turn_calibration;
    if (o.turn_slip_prior_from_robot) {
      TurnSlipOptions slip;
      const auto& odometry = ctx.robot().odometry;
      slip.prior_slip = {0, odometry.turn_slip, odometry.incline_slip};
      slip.prior_information = kTurnSlipPriorInformation;
      turn_slip_ = TurnSlipCalibration(slip);
    }
    glitches_ = EncoderGlitchFilter({ctx.robot().base.max_speed, o.glitch_speed_factor});
    pose_ = {o.initial_pose[0], o.initial_pose[1], o.initial_pose[2]};
    imu_wired_ = ctx.subscribes("imu");
    integrator_ = InertialIntegrator({o.lowpass_a, o.delay_samples});
    if (!o.calibration_file.empty()) {
      calibration_out_ = std::make_unique<io::AtomicOutput>(ctx.output_dir() / o.calibration_file);
      calibration_.open(calibration_out_->temp_path());
      calibration_ << "t,dt,distance,radius,dtheta_odometry,dtheta_inertial,dtheta,weight,var_odometry,"
                      "var_inertial,var_dtheta,dtheta_true\n";
    }

    ctx.subscribe<msgs::odometry_t>("odometry", [this](const msgs::odometry_t& m) { on_odometry(m); });
    ctx.subscribe<msgs::imu_t>("imu", [this](const msgs::imu_t& m) { on_imu(m); });
    if (!ctx.subscribes("scan") && !ctx.subscribes("landmarks"))
      throw std::invalid_argument("node '" + ctx.name() +
                                  "' (odometry_inertial): wire 'scan' or 'landmarks' (the update times)");
    ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& m) { on_update_time(m.utime); });
    if (!ctx.subscribes("scan"))
      ctx.subscribe<msgs::landmark_observations_t>(
          "landmarks", [this](const msgs::landmark_observations_t& m) { on_update_time(m.utime); });
    ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& m) {
      if (!truth_.empty() && m.utime <= truth_.back().first) return;
      truth_.emplace_back(m.utime, m.yaw);
    });
  }

  void finish() override {
    // Scans still waiting are processed with what there is: nothing newer
    // will come, so a scan the data cover is not extrapolated. Each scan's
    // motion is answered (prior, walls, update) before the next goes out.
    while (!pending_.empty()) {
      const int64_t t = pending_.front();
      process(t, !covered_at_end(t));
      ctx_.settle();
    }
    auto& m = ctx_.metrics();
    m.count("scans", scans_);
    m.count("extrapolated", extrapolated_);
    m.count("imu_outage_scans", imu_outage_scans_);
    m.count("odometry_gap_scans", gap_scans_);
    if (glitches_.jumps() > 0) m.set("encoder_glitch_removed_m", glitches_.removed_m());
    if (outage_turns_corrected_ > 0) m.count("outage_scans_slip_corrected", outage_turns_corrected_);
    if (turn_slip_.turns() > 0) {
      const Eigen::Vector3d slip = turn_slip_.slip();
      m.count("turn_slip.turns", turn_slip_.turns());
      m.set("turn_slip.scale", slip(0));
      m.set("turn_slip.per_rad_per_s", slip(1));
      m.set("turn_slip.per_rad_incline", slip(2));
      m.set("turn_slip.variance_per_rad", turn_slip_.variance_per_rad());
    }
    if (scans_ > 0) m.set("mean_odometry_weight", weight_sum_ / double(scans_));
    if (imu_wired_ && !imu_seen()) m.count("imu_never_seen", 1);
    if (calibration_out_) {
      calibration_out_->commit(calibration_);
    }
  }

 private:
  void on_odometry(const msgs::odometry_t& m) {
    const int64_t previous = odometry_.empty() ? 0 : odometry_.newest_utime();
    bool jumped = false;
    const geometry::Pose2 reading = glitches_.correct(m.utime, {m.x, m.y, m.theta}, m.v, jumped);
    if (jumped)
      ctx_.metrics().fault("encoder_glitch", "odometry reading jumped further than the base can move; the jump is "
                                             "taken out of it and of every later reading");
    if (!odometry_.add(m.utime, reading)) {
      ctx_.metrics().dropped("odometry_out_of_order", "odometry", "odometry reading not newer than the last; dropped");
      return;
    }
    if (previous > 0) {
      // The usual interval, slow to follow a gap.
      const double dt = (m.utime - previous) * 1e-6;
      odometry_interval_s_ = odometry_interval_s_ > 0 ? 0.95 * odometry_interval_s_ + 0.05 * std::min(dt, 2 * odometry_interval_s_) : dt;
    }
    newest_data_ = std::max(newest_data_, m.utime);
    try_process();
  }

  void on_imu(const msgs::imu_t& m) {
    if (last_imu_ && m.utime <= last_imu_) {
      ctx_.metrics().dropped("imu_out_of_order", "imu", "IMU sample not newer than the last; dropped");
      return;
    }
    if (last_imu_ && m.utime - last_imu_ > imu_timeout_us_) {
      ctx_.metrics().fault("imu_outage", "no IMU data for " + std::to_string((m.utime - last_imu_) / 1000) +
                                             " ms; odometry only meanwhile");
      integrator_.reset();
    }
    last_imu_ = m.utime;
    integrator_.add(m.utime, {m.gyro[0], m.gyro[1], m.gyro[2]}, m.pitch, m.roll);
    tilt_.add(m.utime, m.pitch, m.roll);
    newest_data_ = std::max(newest_data_, m.utime);
    try_process();
  }

  void on_update_time(int64_t utime) {
    const int64_t latest = pending_.empty() ? last_scan_ : std::max(last_scan_, pending_.back());
    if (have_scan_ && utime <= latest) {
      ctx_.metrics().dropped("scan_out_of_order", "scan", "scan not newer than the last; dropped");
      return;
    }
    pending_.push_back(utime);
    newest_data_ = std::max(newest_data_, utime);
    try_process();
  }

  bool imu_seen() const { return last_imu_ != 0; }
  // No IMU wired, or its heading not wanted: never waited for.
  bool imu_unused() const { return !imu_wired_ || mode_ == HeadingSource::OdometryOnly; }

  // At the end of the data: the odometry reaches the scan, and so does the
  // IMU if there is one (a log without one is not waited for any more).
  bool covered_at_end(int64_t t) const {
    if (odometry_.empty() || odometry_.newest_utime() < t) return false;
    if (imu_unused() || !imu_seen()) return true;
    return !integrator_.empty() && integrator_.newest_utime() >= t;
  }

  bool imu_covers(int64_t t) const {
    if (imu_unused()) return true;
    // A log without an inertial unit: odometry only, after a short wait.
    if (!imu_seen()) return newest_data_ - t > imu_timeout_us_;
    if (!integrator_.empty() && integrator_.newest_utime() >= t) return true;
    // An outage: the IMU has been silent while other data moved on.
    return newest_data_ - std::max(last_imu_, t) > imu_timeout_us_;
  }

  void try_process() {
    while (!pending_.empty()) {
      const int64_t t = pending_.front();
      const bool ready = !odometry_.empty() && odometry_.newest_utime() >= t && imu_covers(t);
      const bool waited_too_long = newest_data_ - t > max_wait_us_;
      if (!ready && !waited_too_long) return;
      process(t, !ready);
    }
  }

  // The inertial heading increment over [t0, t1], if the IMU covers it.
  std::optional<double> inertial_increment(int64_t t0, int64_t t1, bool* extrapolated) const {
    auto h0 = integrator_.heading_at(t0);
    auto h1 = integrator_.heading_at(t1);
    if (h0 && !h1 && !integrator_.empty() && t1 > integrator_.newest_utime() &&
        newest_data_ - last_imu_ <= imu_timeout_us_) {
      // Only late, not out: carry the newest rate forward.
      const int64_t tn = integrator_.newest_utime();
      h1 = *integrator_.heading_at(tn) + integrator_.filtered_rate().z() * (t1 - tn) * 1e-6;
      *extrapolated = true;
    }
    if (!h0 || !h1) return std::nullopt;
    return *h1 - *h0;
  }

  void process(int64_t t, bool forced) {
    pending_.pop_front();
    msgs::motion_t out{};
    out.utime = t;
    const TiltBuffer::Tilt tilt = tilt_.at(t);
    out.pitch = tilt.pitch;
    out.roll = tilt.roll;
    if (!have_scan_) {
      have_scan_ = true;
      last_scan_ = t;
      out.flags = msgs::motion_t::FLAG_FIRST;
      out.odometry_weight = 1;
      publish(out, {0, 0, 0}, Eigen::Matrix3d::Zero());
      return;
    }
    const int64_t t0 = last_scan_;
    last_scan_ = t;
    ++scans_;
    bool extrapolated = false;
    auto o0 = odometry_.at(t0), o1 = odometry_.at(t);
    if (!o1 && !odometry_.empty() && t > odometry_.newest_utime()) {
      o1 = odometry_.newest();  // held: the base is assumed to have stopped
      extrapolated = true;
    }
    if (!o0 && !odometry_.empty() && t0 < odometry_.oldest_utime()) o0 = odometry_.at(odometry_.oldest_utime());
    if (!o0 || !o1) {  // no odometry at all yet
      o0 = o1 = OdometryReading{t, {0, 0, 0}, 0};
      extrapolated = true;
    }
    const geometry::Pose2 d = o1->pose.relative_to(o0->pose);
    double distance = o1->path - o0->path;
    double dtheta_o = d.theta;
    const TiltBuffer::Tilt tilt0 = tilt_.at(t0);
    if (slope_correction_) {
      // Encoders roll along the ground and turn about its normal.
      const double pitch = 0.5 * (tilt0.pitch + tilt.pitch), roll = 0.5 * (tilt0.roll + tilt.roll);
      distance *= std::cos(pitch);
      dtheta_o *= std::cos(roll) / std::cos(pitch);
    }
    const double dt = (t - t0) * 1e-6;
    const OdometryBuffer::SquaredSteps steps = odometry_.squared_steps(t0, t);
    double var_distance = noise_.distance_per_m * std::abs(distance) + noise_.distance_per_reading * steps.distance2;
    double var_odometry = odometry_heading_variance(noise_, distance, dtheta_o) +
                          noise_.turn_per_reading * steps.turn2 + noise_.heading_per_reading * steps.distance2;
    const double odometry_turn_variance =
        var_odometry - noise_.odometry_per_m * std::abs(distance) - noise_.heading_per_reading * steps.distance2;
    // A gap is missing data: longer than the threshold and than a few of
    // the odometry's usual intervals (logs at a few hertz are not gaps).
    const double min_gap = std::max(odometry_gap_s_, 3.0 * odometry_interval_s_);
    if (odometry_.largest_gap(t0, t) > min_gap) {
      out.flags |= msgs::motion_t::FLAG_ODOMETRY_GAP;
      ++gap_scans_;
    }
    // The odometry pose is cumulative: the reading after a gap holds all the
    // motion in it, so a gap inside the interval loses nothing. What is
    // unknown is how that motion was spread when a scan falls inside one:
    // its interpolated pose, off by up to the gap's motion (variance
    // f (1 - f) times its square, largest halfway).
    for (const int64_t end : {t0, t})
      if (const auto g = odometry_.inside_gap(end, min_gap)) {
        const double spread = g->fraction * (1 - g->fraction);
        var_distance += spread * g->distance * g->distance;
        var_odometry += spread * g->turn * g->turn;
      }
    const double var_inertial = inertial_variance(noise_, dt);
    const std::optional<double> dtheta_i =
        imu_unused() ? std::nullopt : inertial_increment(t0, t, &extrapolated);
    const double pitch = 0.5 * (tilt0.pitch + tilt.pitch);
    if (turn_calibration_ && dtheta_i) turn_slip_.add(dtheta_o, *dtheta_i, dt, pitch);
    if (turn_calibration_ && !dtheta_i && imu_wired_ && imu_seen() && mode_ != HeadingSource::OdometryOnly &&
        turn_slip_.ready()) {
      // An outage: the odometry's turn without the slip the gyro showed, and
      // the variance that correction left.
      dtheta_o = turn_slip_.corrected(dtheta_o, dt, pitch);
      if (const auto measured = turn_slip_.variance(dtheta_o)) var_odometry += *measured - odometry_turn_variance;
      ++outage_turns_corrected_;
    }
    FusedHeading h{dtheta_o, var_odometry, 1.0};
    if (dtheta_i) {
      if (mode_ == HeadingSource::Fused) h = fuse_heading(dtheta_o, var_odometry, *dtheta_i, var_inertial);
      else if (mode_ == HeadingSource::InertialHeading) h = {*dtheta_i, var_inertial, 0.0};
    } else if (imu_wired_ && imu_seen() && mode_ != HeadingSource::OdometryOnly) {
      out.flags |= msgs::motion_t::FLAG_IMU_OUTAGE;
      ++imu_outage_scans_;
    }
    if (!dtheta_i || mode_ == HeadingSource::OdometryOnly) out.flags |= msgs::motion_t::FLAG_ODOMETRY_HEADING;
    if (extrapolated || forced) {
      out.flags |= msgs::motion_t::FLAG_EXTRAPOLATED;
      ++extrapolated_;
      ctx_.metrics().fault("extrapolated", "scan at " + std::to_string(t) +
                                               " us is newer than the sensor data; extrapolated");
    }
    ArcMotion arc =
        arc_motion(distance, h.dtheta, var_distance, h.variance,
                   noise_.lateral_per_m * std::abs(distance) + noise_.lateral_per_reading * steps.distance2);
    arc.covariance += Eigen::Vector3d(step_var_xy_, step_var_xy_, step_var_theta_).asDiagonal();
    // What the odometry reported beyond an arc (sideways steps of a log
    // whose odometry was re-anchored) is motion too, where asked for.
    if (off_arc_motion_) {
      const Eigen::Vector2d off_arc = off_arc_offset(d, o1->path - o0->path);
      arc.dx += off_arc.x();
      arc.dy += off_arc.y();
    }
    out.prev_utime = t0;
    out.dx = arc.dx;
    out.dy = arc.dy;
    out.dtheta = arc.dtheta;
    out.odometry_weight = h.odometry_weight;
    weight_sum_ += h.odometry_weight;  // over scans_
    publish(out, {arc.dx, arc.dy, arc.dtheta}, arc.covariance);
    write_calibration(t0, t, dt, distance, dtheta_o, dtheta_i, h, var_odometry, var_inertial);
    const int64_t keep = t0 - 1000000;
    odometry_.prune_before(keep);
    integrator_.prune_before(keep);
    tilt_.prune_before(keep);
  }

  void publish(msgs::motion_t& out, const geometry::Pose2& d, const Eigen::Matrix3d& q) {
    for (int i = 0; i < 9; ++i) out.cov[i] = q(i / 3, i % 3);
    motion_pub_.publish(out);
    // Dead-reckoned pose: compose, and propagate the covariance.
    const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
    Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
    f(0, 2) = -s * d.x - c * d.y;
    f(1, 2) = c * d.x - s * d.y;
    Eigen::Matrix3d g = Eigen::Matrix3d::Identity();
    g.topLeftCorner<2, 2>() << c, -s, s, c;
    pose_cov_ = f * pose_cov_ * f.transpose() + g * q * g.transpose();
    pose_ = pose_.compose(d);
    msgs::pose_t p{};
    p.utime = out.utime;
    p.x = pose_.x;
    p.y = pose_.y;
    p.theta = pose_.theta;
    for (int i = 0; i < 9; ++i) p.cov[i] = pose_cov_(i / 3, i % 3);
    p.pitch = out.pitch;
    p.roll = out.roll;
    pose_pub_.publish(p);
  }

  std::optional<double> true_heading(int64_t t) const {
    for (std::size_t i = 1; i < truth_.size(); ++i) {
      if (truth_[i].first < t) continue;
      const auto& [ta, ya] = truth_[i - 1];
      const auto& [tb, yb] = truth_[i];
      if (t < ta) return std::nullopt;
      const double u = tb > ta ? double(t - ta) / double(tb - ta) : 0.0;
      return ya + u * geometry::angle_diff(yb, ya);
    }
    return std::nullopt;
  }

  void write_calibration(int64_t t0, int64_t t, double dt, double distance, double dtheta_o,
                         const std::optional<double>& dtheta_i, const FusedHeading& h, double var_o, double var_i) {
    if (!calibration_out_) return;
    const auto y0 = true_heading(t0), y1 = true_heading(t);
    const double radius = std::abs(dtheta_o) > 1e-12 ? std::abs(distance / dtheta_o) : 1e12;
    char line[512];
    std::snprintf(line, sizeof line, "%.6f,%.4f,%.6f,%.4g,%.9f,%.9f,%.9f,%.6f,%.6g,%.6g,%.6g,%s\n", t * 1e-6, dt,
                  distance, radius, dtheta_o, dtheta_i.value_or(NAN), h.dtheta, h.odometry_weight, var_o, var_i,
                  h.variance, (y0 && y1) ? std::to_string(geometry::angle_diff(*y1, *y0)).c_str() : "");
    calibration_ << line;
    // Keep the ground truth buffer short too.
    while (truth_.size() > 2 && truth_[1].first < t0 - 1000000) truth_.pop_front();
  }

  NodeContext& ctx_;
  Publisher<msgs::motion_t> motion_pub_;
  Publisher<msgs::pose_t> pose_pub_;
  HeadingSource mode_ = HeadingSource::Fused;
  HeadingNoise noise_;
  bool slope_correction_ = true, off_arc_motion_ = false, imu_wired_ = false;
  int64_t imu_timeout_us_ = 0, max_wait_us_ = 0;
  double odometry_gap_s_ = 0.3;
  double step_var_xy_ = 0, step_var_theta_ = 0;

  OdometryBuffer odometry_;
  InertialIntegrator integrator_;
  TiltBuffer tilt_;
  std::deque<int64_t> pending_;
  std::deque<std::pair<int64_t, double>> truth_;
  int64_t last_scan_ = 0, last_imu_ = 0, newest_data_ = 0;
  bool have_scan_ = false;

  geometry::Pose2 pose_;
  Eigen::Matrix3d pose_cov_ = Eigen::Matrix3d::Zero();
  int64_t scans_ = 0, extrapolated_ = 0, imu_outage_scans_ = 0, gap_scans_ = 0, outage_turns_corrected_ = 0;
  bool turn_calibration_ = true;
  TurnSlipCalibration turn_slip_;
  double weight_sum_ = 0;
  double odometry_interval_s_ = 0;  // running average of the intervals between readings
  EncoderGlitchFilter glitches_{{}};
  std::unique_ptr<io::AtomicOutput> calibration_out_;
  std::ofstream calibration_;
};

}  // namespace wallslam::filters

WALLSLAM_PLUGIN(wallslam::filters::OdometryInertial)
