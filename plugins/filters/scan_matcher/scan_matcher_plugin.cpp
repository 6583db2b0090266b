// scan_matcher: the dead-reckoned motion between two scans refined by
// matching the scan on the few before it (point-to-line ICP with the motion
// as its prior); see README.md.

#include <Eigen/LU>
#include <deque>
#include <optional>

#include "motion_noise_scale.hpp"
#include "point_to_line_icp.hpp"
#include "scan_matcher_parameters.hpp"
#include "scan_points.hpp"
#include "wallslam/geometry/pose2.hpp"
#include "wallslam/geometry/tilt.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::filters {

using namespace core;

class ScanMatcher : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("scan_matcher", PluginKind::Filter,
                 "Refines the dead-reckoned motion between scans by point-to-line ICP of each scan on the few "
                 "before it, with the motion as its prior");
    matcher_params().declare(s);
    icp_params().declare(s);
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans");
    s.subscribes_port<msgs::motion_t>("motion", "Dead-reckoned motion between scans");
    s.publishes_port<msgs::motion_t>("motion", "The motion, refined where the scans agree on it");
    return s;
  }

  explicit ScanMatcher(NodeContext& ctx) : ctx_(ctx), pub_(ctx.publisher<msgs::motion_t>("motion")) {
    options_ = matcher_params().read(ctx.params());
    icp_ = icp_params().read(ctx.params());
    icp_.min_distance = std::min(icp_.max_distance, icp_.min_distance);
    MotionNoiseScaleOptions noise;
    noise.window = options_.noise_window;
    noise.min_scale = options_.noise_scale_min;
    noise.max_scale = options_.noise_scale_max;
    noise_ = MotionNoiseScale(noise);
    ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& s) { scans_.push_back(s); });
    ctx.subscribe<msgs::motion_t>("motion", [this](const msgs::motion_t& m) { on_motion(m); });
  }

  void finish() override {
    auto& m = ctx_.metrics();
    m.count("motions", motions_);
    m.count("matched", matched_);
    m.count("refused_by_gate", refused_gate_);
    m.count("too_few_matches", too_few_);
    m.count("without_scan", without_scan_);
    m.count("inertial_heading", with_inertial_);
    if (matched_ > 0) {
      m.set("mean_match_fraction", fraction_sum_ / static_cast<double>(matched_));
      m.set("mean_residual_m", residual_sum_ / static_cast<double>(matched_));
    }
    if (options_.learn_noise) {
      m.set("odometry_variance_scale_forward", noise_.scale(0));
      m.set("odometry_variance_scale_sideways", noise_.scale(1));
      m.set("odometry_variance_scale_turn", noise_.scale(2));
    }
  }

 private:
  void on_motion(const msgs::motion_t& m) {
    ++motions_;
    // The scan of this motion; older scans without a motion are dropped.
    while (!scans_.empty() && scans_.front().utime < m.utime) scans_.pop_front();
    if (scans_.empty() || scans_.front().utime != m.utime) {
      ++without_scan_;
      pub_.publish(m);
      return;
    }
    std::vector<Eigen::Vector2d> points = robot_frame_points(scans_.front(), m);
    scans_.pop_front();
    msgs::motion_t out = m;
    const bool first = m.flags & msgs::motion_t::FLAG_FIRST;
    const bool wanted = !options_.only_odometry_heading || (m.flags & msgs::motion_t::FLAG_ODOMETRY_HEADING);
    if (!wanted && !first) ++with_inertial_;
    if (first) window_.clear();
    if (options_.enabled && wanted && !first && !window_.empty()) refine(out, points);
    remember(std::move(points), out);
    pub_.publish(out);
  }

  // The scan joins the window at the pose its motion (as published) puts
  // it, and the oldest leaves beyond `window_scans`.
  void remember(std::vector<Eigen::Vector2d> points, const msgs::motion_t& m) {
    const geometry::Pose2 pose =
        window_.empty() ? geometry::Pose2{} : window_.back().pose.compose({m.dx, m.dy, m.dtheta});
    window_.push_back({pose, std::move(points), std::nullopt});
    while (static_cast<int>(window_.size()) > options_.window_scans) window_.pop_front();
  }

  // The window's scans with their lines, in the frame of the last of them.
  // The lines of a scan are found when it is first matched on: a run with a
  // gyro never needs them.
  LineScan window_reference() {
    LineScan reference;
    const geometry::Pose2& last = window_.back().pose;
    for (WindowScan& w : window_) {
      if (!w.lines) w.lines = LineScan::from_points(std::move(w.points), icp_);
      const geometry::Pose2 at = w.pose.relative_to(last);
      reference.append(*w.lines, Eigen::Vector3d(at.x, at.y, at.theta));
    }
    return reference;
  }

  void refine(msgs::motion_t& m, const std::vector<Eigen::Vector2d>& points) {
    Eigen::Matrix3d dead_reckoning;
    for (int i = 0; i < 9; ++i) dead_reckoning(i / 3, i % 3) = m.cov[i];
    // A motion without uncertainty cannot be refined (and a singular prior
    // would not invert).
    if (!(dead_reckoning.determinant() > 0)) return;
    // The motion goes on with the variance learned, matched or not.
    const Eigen::Matrix3d q = options_.learn_noise ? noise_.scaled(dead_reckoning) : dead_reckoning;
    for (int i = 0; i < 9; ++i) m.cov[i] = q(i / 3, i % 3);
    const Eigen::Vector3d prior(m.dx, m.dy, m.dtheta);
    const LineScan reference = window_reference();
    const IcpResult r = match_scans(reference, points, prior, q, icp_);
    if (!r.ok) {
      ++too_few_;
      return;
    }
    if (r.prior_mahalanobis2 > options_.gate_chi2) {
      ++refused_gate_;
      return;
    }
    ++matched_;
    if (options_.learn_noise) noise_.add(dead_reckoning, prior, q, r.motion, r.cov);
    fraction_sum_ += r.match_fraction;
    residual_sum_ += r.rms_residual;
    m.dx = r.motion.x();
    m.dy = r.motion.y();
    m.dtheta = r.motion.z();
    for (int i = 0; i < 9; ++i) m.cov[i] = r.cov(i / 3, i % 3);
  }

  // The scan's returns on the robot's level plane (pitch and roll of the
  // motion's time), without ground hits and far points.
  std::vector<Eigen::Vector2d> robot_frame_points(const msgs::laser_scan_t& scan, const msgs::motion_t& m) const {
    std::vector<Eigen::Vector2d> out;
    if (scan.nranges == 0 || !(scan.angle_increment > 0) || !std::isfinite(scan.angle_min)) return out;
    const features::ScanPoints s = features::ScanPoints::from_scan(scan, m.pitch, m.roll);
    const Eigen::Vector2d offset = geometry::mount_horizontal_offset(
        {scan.sensor_pose[0], scan.sensor_pose[1], scan.sensor_pose[2]}, m.pitch, m.roll);
    const double ground = -(s.laser_height - kGroundMargin);
    for (const features::ScanPoint& p : s.beams)
      if (p.valid && p.range <= options_.max_range && !(s.laser_height > kGroundMargin && p.height < ground))
        out.push_back(offset + p.h);
    return out;
  }

  static constexpr double kGroundMargin = 0.1;  // m: returns this close to the ground are ground
  NodeContext& ctx_;
  Publisher<msgs::motion_t> pub_;
  ScanMatcherOptions options_;
  IcpOptions icp_;
  MotionNoiseScale noise_;
  std::deque<msgs::laser_scan_t> scans_;
  // The last scans, each at its pose in the matcher's own frame (the
  // published motions composed): the next scan is matched on all of them.
  // Its points move into its lines when they are first needed.
  struct WindowScan {
    geometry::Pose2 pose;
    std::vector<Eigen::Vector2d> points;
    std::optional<LineScan> lines;
  };
  std::deque<WindowScan> window_;
  int64_t motions_ = 0, with_inertial_ = 0, matched_ = 0, refused_gate_ = 0, too_few_ = 0, without_scan_ = 0;
  double fraction_sum_ = 0, residual_sum_ = 0;
};

}  // namespace wallslam::filters

WALLSLAM_PLUGIN(wallslam::filters::ScanMatcher)
