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
  wall_slam_params().declare(s);
  slam_node_params().declare(s);
  GroundTruthAnchor::declare(s, "initial_pose");
  heading_bias_params().declare(s);
  slam_health_params().declare(s);
  repair_params().declare(s);
  smoother_params().declare(s);
  s.subscribes_port<msgs::motion_t>("motion", "Dead-reckoned motion between scans, with tilt");
  s.subscribes_port<msgs::wall_observations_t>("walls", "Walls found in each scan", false);
  s.subscribes_port<msgs::landmark_observations_t>("landmarks", "Range-bearing point landmarks", false);
  s.subscribes_port<msgs::trigger_t>("trigger", "Requests for a global update (compressed filter)", false);
  s.publishes_port<msgs::pose_prior_t>("prior", "Predicted pose and nearby map walls, before each scan's walls");
  s.publishes_port<msgs::pose_t>("pose", "Estimated pose with covariance, after each scan");
  s.publishes_port<msgs::map_t>("map", "The map: points with covariance, walls as point pairs");
  s.publishes_port<msgs::pose_corrections_t>("corrections",
                                 "After a repair: the replayed scans' poses, re-estimated without the bad wall; at the "
                                 "end of the run (smooth): every scan's pose, smoothed");
}

SlamNode::SlamNode(core::NodeContext& ctx, const BackendFactory& make_backend)
    : ctx_(ctx),
      prior_pub_(ctx.publisher<msgs::pose_prior_t>("prior")),
      pose_pub_(ctx.publisher<msgs::pose_t>("pose")),
      map_pub_(ctx.publisher<msgs::map_t>("map")),
      corrections_pub_(ctx.publisher<msgs::pose_corrections_t>("corrections")),
      repair_(repair_params().read(ctx.params())),
      anchor_(ctx),
      options_(slam_node_params().read(ctx.params())),
      heading_bias_(heading_bias_params().read(ctx.params())),
      health_(slam_health_params().read(ctx.params())),
      smoother_(smoother_params().read(ctx.params())) {
  const core::Params& p = ctx.params();
  std::unique_ptr<FilterBackend> backend = make_backend();
  backend->set_health_report([&ctx](const std::string& what) { ctx.metrics().fault("covariance", what); });
  slam_ = std::make_unique<WallSlam>(std::move(backend), wall_slam_params().read(p));
  slam_->keep_pose_chain(smoother_.enabled);
  if (!options_.trace_file.empty()) {
    trace_output_ = std::make_unique<core::io::AtomicOutput>(ctx.output_dir() / options_.trace_file);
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
  if (m.utime <= received_utime_) {
    ctx_.metrics().dropped("motion_out_of_order", "motion", "motion not newer than the last; dropped");
    return;
  }
  received_utime_ = m.utime;
  // A scan's walls come after its motion. Motions that overtake them (a
  // dead reckoning catching up after an odometry gap sends several at
  // once) wait, so that each scan's walls meet the state of their own time
  // and its prior goes out from it.
  if (pending_pose_ >= 0) {
    waiting_motions_.push_back(m);
    // Walls that stopped coming altogether (their node gone) do not hold
    // the filter for ever: past this many waiting motions it goes on.
    if (waiting_motions_.size() > kMaxWaitingMotions) {
      ctx_.metrics().count("scans_without_walls");
      end_scan(pending_pose_);
      process_waiting_motion();
    }
    return;
  }
  process_motion(m);
}

void SlamNode::process_motion(const msgs::motion_t& m) {
  if (!started_) {
    const auto& x = options_.initial_pose;
    const auto& s = options_.initial_sigma;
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
  repair_.predict(slam_, corrected);
  turn_.predicted_heading = slam_->backend().pose()(2);
}

void SlamNode::learn_heading_bias() {
  if (!turn_.inertial) return;
  const double correction = geometry::angle_diff(slam_->backend().pose()(2), turn_.predicted_heading);
  heading_bias_.observe(correction, turn_.dt, turn_.odometry_weight);
  turn_.inertial = false;
}

bool SlamNode::waiting_for(int64_t utime) const {
  return std::any_of(waiting_motions_.begin(), waiting_motions_.end(),
                     [utime](const msgs::motion_t& m) { return m.utime == utime; });
}

void SlamNode::process_waiting_motion() {
  if (waiting_motions_.empty()) return;
  const msgs::motion_t m = waiting_motions_.front();
  waiting_motions_.pop_front();
  process_motion(m);
}

void SlamNode::on_walls(const msgs::wall_observations_t& w) {
  // The walls of a later scan: the pending scans before it have none coming.
  while (pending_pose_ >= 0 && w.utime > pending_pose_ && waiting_for(w.utime)) {
    ctx_.metrics().count("scans_without_walls");
    end_scan(pending_pose_);
    process_waiting_motion();
  }
  if (w.utime != pending_pose_) {
    ctx_.metrics().dropped("walls_unmatched", "walls", "walls at " + std::to_string(w.utime) +
                                                 " us do not belong to the scan being processed; dropped");
    return;
  }
  repair_.observe_walls(slam_, w);
  report_repairs();
  end_scan(w.utime);
  process_waiting_motion();
}

void SlamNode::on_landmarks(const msgs::landmark_observations_t& l) {
  landmarks_.push_back(l);
  if (started_ && l.utime <= motion_utime_) apply_waiting_landmarks();
}

void SlamNode::apply_waiting_landmarks() {
  while (!landmarks_.empty() && landmarks_.front().utime <= motion_utime_) {
    repair_.observe_landmarks(slam_, landmarks_.front());
    landmarks_.pop_front();
  }
}

void SlamNode::end_scan(int64_t utime) {
  pending_pose_ = -1;
  learn_heading_bias();
  pose_pub_.publish(slam_->pose_message(utime));
  ++scans_;
  judge_scan(utime);
  after_scan(utime);
  if (options_.map_every > 0 && scans_ % options_.map_every == 0) publish_map(utime);
}

void SlamNode::judge_scan(int64_t utime) {
  const WallSlamStats& st = slam_->stats();
  const int64_t updates = st.wall_updates + st.endpoint_updates + st.landmark_updates;
  ScanOutcome scan;
  scan.utime = utime;
  scan.localised = updates > updates_;
  scan.relocalising = slam_->relocalising();
  scan.position_sigma = slam_->position_sigma();
  updates_ = updates;
  if (auto lost = health_.after_scan(scan, slam_->options().relocalise_sigma)) ctx_.metrics().fault("lost_track", *lost);
  for (const auto& [kind, text] : health_.guard_faults(scan, st, slam_->options())) ctx_.metrics().fault(kind, text);
}

std::size_t SlamNode::live_walls() const {
  const auto& walls = slam_->walls();
  return static_cast<std::size_t>(std::count_if(walls.begin(), walls.end(), [](const MapWall& w) { return !w.removed; }));
}

std::vector<WallSegment2> SlamNode::live_segments() const {
  std::vector<WallSegment2> segments;
  for (const MapWall& w : slam_->walls())
    if (!w.removed) segments.emplace_back(slam_->backend().point(w.p[0]), slam_->backend().point(w.p[1]));
  return segments;
}

void SlamNode::report_repairs() {
  const auto& repairs = repair_.repairs();
  for (; repairs_reported_ < repairs.size(); ++repairs_reported_) {
    const RepairRecord& r = repairs[repairs_reported_];
    char text[300];
    if (r.scans_replayed > 0)
      std::snprintf(text, sizeof text,
                    "wall %d was seen through (%.1f s of input): went back %.1f s and replayed %lld scans without it",
                    r.wall, health_.seconds_since_start(r.utime), r.seconds_back,
                    static_cast<long long>(r.scans_replayed));
    else
      std::snprintf(text, sizeof text, "wall %d was seen through (%.1f s of input): taken out of the map", r.wall,
                    health_.seconds_since_start(r.utime));
    ctx_.metrics().fault("bad_wall", text);
  }
  publish_corrections(repair_.take_corrections());
  if (repair_.outgrown() && !outgrown_said_) {
    outgrown_said_ = true;
    ctx_.metrics().fault("repair_in_place", "the state outgrew repair_max_states (" +
                                                std::to_string(slam_->backend().state_size()) +
                                                " states): no more copies; bad walls are taken out where they are");
  }
}

void SlamNode::repair_metrics(core::NodeMetrics& m) const {
  const WallSlamStats& st = slam_->stats();
  m.count("seen_through", st.seen_through);
  m.count("removed_observations", st.removed_observations);
  m.count("divergences", st.divergences);
  m.count("fused_pieces", st.fused_pieces);
  m.count("repairs", static_cast<int64_t>(repair_.repairs().size()));
  for (const RepairRecord& r : repair_.repairs()) {
    nlohmann::ordered_json j;
    j["wall"] = r.wall;
    j["t"] = health_.seconds_since_start(r.utime);
    j["seconds_back"] = r.seconds_back;
    j["scans_replayed"] = r.scans_replayed;
    j["inputs_replayed"] = r.inputs_replayed;
    m.record("repairs", j);
    m.record_time("repairs", r.cost_ms);
  }
}

void SlamNode::global_update(const std::string& reason) {
  if (slam_->backend().complete()) return;
  repair_.global_update(slam_);
  ctx_.metrics().count("global_updates." + reason);
}

void SlamNode::publish_corrections(const std::vector<msgs::pose_t>& poses) {
  if (poses.empty()) return;
  msgs::pose_corrections_t c{};
  c.utime = motion_utime_;
  c.poses = poses;
  c.nposes = static_cast<int32_t>(poses.size());
  corrections_pub_.publish(c);
}

void SlamNode::smooth_trajectory_at_end() {
  if (!smoother_.enabled) return;
  SmoothedTrajectory t;
  const std::vector<msgs::pose_t> poses = slam_->smoothed_poses(smoother_, &t);
  publish_corrections(poses);
  auto& m = ctx_.metrics();
  m.count("smoothed_scans", static_cast<int64_t>(poses.size()));
  m.count("smoothing_iterations", t.iterations);
  m.count("smoothing_measurements", t.measurements);
  m.count("smoothing_outliers", t.outliers);
  m.count("smoothing_unmapped", t.unmapped);
  m.set("smoothing_max_shift_m", t.max_shift_m);
  if (!poses.empty() && !t.converged)
    m.fault("smoothing", "the smoothing did not settle in " + std::to_string(t.iterations) +
                             " iterations (smooth_iterations): the trajectory written is its last iterate");
}

void SlamNode::publish_map(int64_t utime) { map_pub_.publish(slam_->map_message(utime)); }

void SlamNode::finish() {
  if (pending_pose_ >= 0) end_scan(pending_pose_);
  while (!waiting_motions_.empty()) {  // scans whose walls never came
    ctx_.metrics().count("scans_without_walls");
    process_waiting_motion();
    if (pending_pose_ >= 0) end_scan(pending_pose_);
  }
  if (trace_output_) {
    trace_output_->commit(trace_);
  }
  if (!landmarks_.empty()) ctx_.metrics().count("landmarks_after_last_motion", static_cast<int64_t>(landmarks_.size()));
  if (!started_) return;
  // The map goes out complete.
  global_update("end_of_run");
  publish_map(motion_utime_);  // the last scan's pose went out at this time
  smooth_trajectory_at_end();
  auto& m = ctx_.metrics();
  const WallSlamStats& st = slam_->stats();
  const FilterBackend& b = slam_->backend();
  m.count("scans", scans_);
  m.count("walls", static_cast<int64_t>(live_walls()));
  m.count("doubled_walls", count_doubled_walls(live_segments()));
  m.count("points", static_cast<int64_t>(b.point_ids().size()));
  m.count("state_size", static_cast<int64_t>(b.state_size()));
  m.count("chain_depth", b.chain_depth());
  m.count("global_updates", b.global_updates());
  m.count("wall_updates", st.wall_updates);
  m.count("endpoint_updates", st.endpoint_updates);
  m.count("walls_added", st.walls_added);
  m.count("corners_shared", st.corners_shared);
  m.count("gate_rejections", st.gate_rejections);
  m.count("regate_rejections", st.regate_rejections);
  m.count("ambiguous_observations", st.ambiguous);
  m.count("joint_rejections", st.joint_rejections);
  m.count("unsupported_scans", st.unsupported_scans);
  m.count("scan_doubts", st.scan_doubts);
  m.count("walls_held_back", st.walls_held_back);
  m.count("relocalise_given_up", st.relocalise_given_up);
  m.count("skipped_observations", st.skipped);
  m.count("extended_ends", st.extended_ends);
  m.count("failed_updates", st.failed_updates);
  m.count("landmark_updates", st.landmark_updates);
  m.count("right_angle_updates", st.right_angle_updates);
  m.count("right_angle_rejections", st.right_angle_rejections);
  m.count("right_angle_headings", st.right_angle_headings);
  m.count("right_angle_doubts", st.right_angle_doubts);
  m.count("landmarks_added", st.landmarks_added);
  if (st.wall_updates > 0) m.set("wall_nis_mean", st.wall_nis_sum / static_cast<double>(st.wall_updates));
  if (heading_bias_.enabled()) m.set("heading_bias_deg_h", geometry::rad2deg(heading_bias_.bias()) * 3600);
  repair_metrics(m);
  backend_metrics(m);
  health_.report(st, live_walls(), m);
}

}  // namespace wallslam::filters
