#include "slam_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

namespace msgs = core::msgs;
using core::PluginSpec;

void add_slam_node_interface(PluginSpec& s) {
  s.choice("init_method", "full", {"full", "paper", "large_variance"},
           "How new wall ends enter the state: full (correlated with everything through the pose), "
           "paper (scan-fit plus pose variance, pose correlation only), large_variance (consistent, forgets the first view)");
  s.param("large_variance", 100.0, "m^2", "Variance of new points for init_method=large_variance").min(1e-6);
  s.param("gate_chi2", 13.8, "", "Walls: Mahalanobis gate (2 dof; 13.8 = 99.9 %)").min(0.1);
  s.param("endpoint_gate_chi2", 10.8, "", "Endpoint bearings: Mahalanobis gate (1 dof)").min(0.1);
  s.param("rho_noise_floor", 0.01, "m", "Added (as a sigma) to each observed wall distance").min(0);
  s.param("alpha_noise_floor_deg", 0.11, "deg", "Added (as a sigma) to each observed wall angle and end bearing").min(0);
  s.param("unseen_end_sigma", 1.0, "m", "Sigma along the wall of a new wall's ends that were not seen as real").min(0.01);
  s.param("use_endpoints", true, "", "Update with the bearings of real wall ends");
  s.param("extend_walls", true, "", "Move a wall's open ends out to what was seen of it");
  s.param("min_new_wall_length", 1.0, "m", "Shortest new wall added to the map").min(0);
  s.param("corner_reuse_distance", 1.0, "m", "A new wall's corner joins an existing endpoint this close").min(0);
  s.param("association_overlap", 3.0, "m", "An observed extent may lie this far beyond a map wall's ends").min(0);
  s.param("prior_range", 45.0, "m", "Map walls within this distance go into the prior").min(0);
  s.param("lost_sigma", 5.0, "m", "Position sigma beyond which the pose is reported lost").min(0);
  s.param("landmark_gate_chi2", 13.8, "", "Landmarks without an id: Mahalanobis gate (2 dof)").min(0.1);
  s.param("landmark_range_floor", 0.01, "m", "Smallest landmark range sigma").min(0);
  s.param("landmark_bearing_floor_deg", 0.11, "deg", "Smallest landmark bearing sigma").min(0);
  s.param("initial_pose", std::vector<double>{0, 0, 0}, "m, m, rad", "Pose at the first scan").size(3);
  s.param("initial_sigma", std::vector<double>{0.0, 0.0, 0.0}, "m, m, deg",
          "Sigma of the initial pose (0: the map frame is the start pose)").size(3);
  GroundTruthAnchor::declare(s, "initial_pose");
  s.param("trace_file", "", "",
          "If set, every measurement update as CSV (t,kind,feature,nu0,nu1,nis,accepted; output folder)");
  s.param("map_every", 0, "scans", "Publish the map every this many scans (0: only at the end)").min(0);
  s.param("heading_bias_time_constant", 150.0, "s",
          "Learn the dead reckoning's heading-rate bias from the map's heading corrections over about this long, "
          "and take it off each motion (0: off)").min(0);
  s.param("heading_bias_max_deg_s", 0.02, "deg/s", "Largest heading-rate bias learned (and per-scan correction used)")
      .min(1e-6);
  s.subscribes_port<msgs::motion_t>("motion", "Dead-reckoned motion between scans, with tilt");
  s.subscribes_port<msgs::wall_observations_t>("walls", "Walls found in each scan", false);
  s.subscribes_port<msgs::landmark_observations_t>("landmarks", "Range-bearing point landmarks", false);
  s.subscribes_port<msgs::trigger_t>("trigger", "Requests for a global update (compressed filter)", false);
  s.publishes_port<msgs::pose_prior_t>("prior", "Predicted pose and nearby map walls, before each scan's walls");
  s.publishes_port<msgs::pose_t>("pose", "Estimated pose with covariance, after each scan");
  s.publishes_port<msgs::map_t>("map", "The map: points with covariance, walls as point pairs");
}

namespace {

WallSlamOptions slam_options(const core::Params& p) {
  WallSlamOptions o;
  o.init = parse_init_method(p.get_string("init_method"));
  o.large_variance = p.get_double("large_variance");
  o.gate_chi2 = p.get_double("gate_chi2");
  o.bearing_gate_chi2 = p.get_double("endpoint_gate_chi2");
  o.rho_noise_floor = p.get_double("rho_noise_floor");
  o.alpha_noise_floor = geometry::deg2rad(p.get_double("alpha_noise_floor_deg"));
  o.unseen_end_sigma = p.get_double("unseen_end_sigma");
  o.use_endpoints = p.get_bool("use_endpoints");
  o.extend_walls = p.get_bool("extend_walls");
  o.min_new_wall_length = p.get_double("min_new_wall_length");
  o.corner_reuse_distance = p.get_double("corner_reuse_distance");
  o.association_overlap = p.get_double("association_overlap");
  o.prior_range = p.get_double("prior_range");
  o.lost_sigma = p.get_double("lost_sigma");
  o.landmark_gate_chi2 = p.get_double("landmark_gate_chi2");
  o.landmark_range_floor = p.get_double("landmark_range_floor");
  o.landmark_bearing_floor = geometry::deg2rad(p.get_double("landmark_bearing_floor_deg"));
  return o;
}

HeadingBiasOptions heading_bias_options(const core::Params& p) {
  HeadingBiasOptions o;
  o.time_constant = p.get_double("heading_bias_time_constant");
  o.max_rate = geometry::deg2rad(p.get_double("heading_bias_max_deg_s"));
  return o;
}

}  // namespace

SlamNode::SlamNode(core::NodeContext& ctx, const BackendFactory& make_backend)
    : ctx_(ctx),
      prior_pub_(ctx.publisher<msgs::pose_prior_t>("prior")),
      pose_pub_(ctx.publisher<msgs::pose_t>("pose")),
      map_pub_(ctx.publisher<msgs::map_t>("map")),
      anchor_(ctx),
      heading_bias_(heading_bias_options(ctx.params())) {
  const core::Params& p = ctx.params();
  std::unique_ptr<FilterBackend> backend = make_backend();
  backend->set_health_report([&ctx](const std::string& what) { ctx.metrics().fault("covariance", what); });
  slam_ = std::make_unique<WallSlam>(std::move(backend), slam_options(p));
  map_every_ = static_cast<int>(p.get_int("map_every"));
  if (!p.get_string("trace_file").empty()) {
    trace_output_ = std::make_unique<core::io::AtomicOutput>(ctx.output_dir() / p.get_string("trace_file"));
    trace_.open(trace_output_->temp_path());
    trace_ << "t,kind,feature,nu0,nu1,nis,accepted\n";
    slam_->trace_updates([this](const UpdateRecord& r) { write_trace(r); });
  }
  walls_wired_ = ctx.subscribes("walls");
  ctx.subscribe<msgs::motion_t>("motion", [this](const msgs::motion_t& m) { on_motion(m); });
  ctx.subscribe<msgs::wall_observations_t>("walls", [this](const msgs::wall_observations_t& w) { on_walls(w); });
  ctx.subscribe<msgs::landmark_observations_t>("landmarks",
                                               [this](const msgs::landmark_observations_t& l) { on_landmarks(l); });
  ctx.subscribe<msgs::trigger_t>("trigger", [this](const msgs::trigger_t& t) {
    global_update(t.reason.empty() ? "requested" : t.reason);
    publish_map(motion_utime_);
  });
}

void SlamNode::write_trace(const UpdateRecord& r) {
  char line[200];
  std::snprintf(line, sizeof line, "%.6f,%c,%d,%.6g,%.6g,%.4g,%d\n", r.utime * 1e-6, r.kind, r.feature,
                r.innovation.size() > 0 ? r.innovation(0) : 0.0, r.innovation.size() > 1 ? r.innovation(1) : 0.0, r.nis,
                r.accepted ? 1 : 0);
  trace_ << line;
}

void SlamNode::on_motion(const msgs::motion_t& m) {
  if (started_ && m.utime <= motion_utime_) {
    ctx_.metrics().fault("motion_out_of_order", "motion not newer than the last; dropped");
    return;
  }
  if (pending_pose_ >= 0) {
    ctx_.metrics().count("scans_without_walls");
    end_scan(pending_pose_);
  }
  if (!started_) {
    const auto& x = ctx_.params().get_doubles("initial_pose");
    const auto& s = ctx_.params().get_doubles("initial_sigma");
    const Eigen::Vector3d sigma(s[0], s[1], geometry::deg2rad(s[2]));
    Eigen::Vector3d start(x[0], x[1], x[2]);
    if (anchor_.wanted()) {
      if (const auto& a = anchor_.pose()) start = Eigen::Vector3d(a->x, a->y, a->theta);
      else ctx_.metrics().fault("no_anchor", "no ground truth before the first motion; map frame at initial_pose");
    }
    slam_->start(start, sigma.cwiseAbs2().asDiagonal());
    started_ = true;
  }
  predict(m);
  motion_utime_ = m.utime;
  prior_pub_.publish(slam_->prior_message(m.utime));
  apply_waiting_landmarks();
  if (walls_wired_) pending_pose_ = m.utime;
  else end_scan(m.utime);
}

void SlamNode::predict(const msgs::motion_t& m) {
  turn_ = {};
  turn_.dt = m.prev_utime > 0 && m.utime > m.prev_utime ? (m.utime - m.prev_utime) * 1e-6 : 0.0;
  turn_.odometry_weight = std::clamp(m.odometry_weight, 0.0, 1.0);
  turn_.inertial = heading_bias_.enabled() && !(m.flags & msgs::motion_t::FLAG_IMU_OUTAGE);
  msgs::motion_t corrected = m;
  if (turn_.inertial) corrected.dtheta = heading_bias_.corrected_turn(m.dtheta, turn_.dt, turn_.odometry_weight);
  slam_->predict(corrected);
  turn_.predicted_heading = slam_->backend().pose()(2);
}

void SlamNode::learn_heading_bias() {
  if (!turn_.inertial) return;
  const double correction = geometry::angle_diff(slam_->backend().pose()(2), turn_.predicted_heading);
  heading_bias_.observe(correction, turn_.dt, turn_.odometry_weight);
  turn_.inertial = false;
}

void SlamNode::on_walls(const msgs::wall_observations_t& w) {
  if (w.utime != pending_pose_) {
    ctx_.metrics().fault("walls_unmatched", "walls at " + std::to_string(w.utime) +
                                                 " us do not belong to the scan being processed; dropped");
    return;
  }
  slam_->observe_walls(w);
  end_scan(w.utime);
}

void SlamNode::on_landmarks(const msgs::landmark_observations_t& l) {
  landmarks_.push_back(l);
  if (started_ && l.utime <= motion_utime_) apply_waiting_landmarks();
}

void SlamNode::apply_waiting_landmarks() {
  while (!landmarks_.empty() && landmarks_.front().utime <= motion_utime_) {
    slam_->observe_landmarks(landmarks_.front());
    landmarks_.pop_front();
  }
}

void SlamNode::end_scan(int64_t utime) {
  pending_pose_ = -1;
  learn_heading_bias();
  pose_pub_.publish(slam_->pose_message(utime));
  ++scans_;
  after_scan(utime);
  if (map_every_ > 0 && scans_ % map_every_ == 0) publish_map(utime);
}

void SlamNode::global_update(const std::string& reason) {
  if (slam_->backend().complete()) return;
  slam_->global_update();
  ctx_.metrics().count("global_updates." + reason);
}

void SlamNode::publish_map(int64_t utime) { map_pub_.publish(slam_->map_message(utime)); }

void SlamNode::finish() {
  if (pending_pose_ >= 0) end_scan(pending_pose_);
  if (trace_output_) {
    trace_.close();
    trace_output_->commit();
  }
  if (!landmarks_.empty()) ctx_.metrics().count("landmarks_after_last_motion", static_cast<int64_t>(landmarks_.size()));
  if (!started_) return;
  // The map goes out complete.
  global_update("end_of_run");
  publish_map(motion_utime_);  // the last scan's pose went out at this time
  auto& m = ctx_.metrics();
  const WallSlamStats& st = slam_->stats();
  const FilterBackend& b = slam_->backend();
  m.count("scans", scans_);
  m.count("walls", static_cast<int64_t>(slam_->walls().size()));
  m.count("points", static_cast<int64_t>(b.point_ids().size()));
  m.count("state_size", static_cast<int64_t>(b.state_size()));
  m.count("chain_depth", b.chain_depth());
  m.count("global_updates", b.global_updates());
  m.count("wall_updates", st.wall_updates);
  m.count("endpoint_updates", st.endpoint_updates);
  m.count("walls_added", st.walls_added);
  m.count("corners_shared", st.corners_shared);
  m.count("gate_rejections", st.gate_rejections);
  m.count("skipped_observations", st.skipped);
  m.count("extended_ends", st.extended_ends);
  m.count("failed_updates", st.failed_updates);
  m.count("landmark_updates", st.landmark_updates);
  m.count("landmarks_added", st.landmarks_added);
  if (st.wall_updates > 0) m.set("wall_nis_mean", st.wall_nis_sum / static_cast<double>(st.wall_updates));
  if (heading_bias_.enabled()) m.set("heading_bias_deg_h", geometry::rad2deg(heading_bias_.bias()) * 3600);
  backend_metrics(m);
}

}  // namespace wallslam::filters
