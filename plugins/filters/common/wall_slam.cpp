#include "wall_slam.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

namespace msgs = core::msgs;
using geometry::angle_diff;

WallSlam::WallSlam(std::unique_ptr<FilterBackend> backend, WallSlamOptions options)
    : backend_(std::move(backend)),
      options_(options),
      alpha_floor_(geometry::deg2rad(options.alpha_noise_floor_deg)),
      landmark_bearing_floor_(geometry::deg2rad(options.landmark_bearing_floor_deg)),
      max_innovation_angle_(geometry::deg2rad(options.max_innovation_deg)) {}

void WallSlam::start(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov) {
  backend_->reset(pose, cov);
  if (keep_chain_) chain_.start(pose, cov);
}

void WallSlam::predict(const msgs::motion_t& m) {
  // Pitch is positive nose down: forward travel then descends.
  height_ -= m.dx * std::tan(std::clamp(0.5 * (pitch_ + m.pitch), -1.2, 1.2));
  pitch_ = m.pitch;
  roll_ = m.roll;
  tilt_known_ = !(m.flags & msgs::motion_t::FLAG_IMU_OUTAGE);
  odometry_heading_ = (m.flags & msgs::motion_t::FLAG_ODOMETRY_HEADING) != 0;
  const bool moved = !(m.flags & msgs::motion_t::FLAG_FIRST);
  Eigen::Matrix3d q;
  for (int i = 0; i < 9; ++i) q(i / 3, i % 3) = m.cov[i];
  if (keep_chain_)
    chain_.step(m.utime, moved, Eigen::Vector3d(m.dx, m.dy, m.dtheta), q, m.pitch, m.roll,
                {backend_->pose(), backend_->pose_cov(), lost()});
  if (!moved) return;
  backend_->predict(Eigen::Vector3d(m.dx, m.dy, m.dtheta), q);
  last_step_ = std::hypot(m.dx, m.dy);
  ++stats_.predictions;
}

void WallSlam::grow_pose_doubt(double position_sigma, double heading_sigma) {
  // A zero motion with this noise: the pose's covariance grows, alike in both filters.
  const double p = position_sigma * position_sigma;
  const Eigen::Matrix3d q = Eigen::Vector3d(p, p, heading_sigma * heading_sigma).asDiagonal();
  backend_->predict(Eigen::Vector3d::Zero(), q);
  if (keep_chain_) chain_.add_doubt(q);
}

double WallSlam::position_sigma() const {
  const Eigen::Matrix3d p = backend_->pose_cov();
  return std::sqrt(std::max(0.0, p(0, 0) + p(1, 1)));
}

bool WallSlam::lost() const { return position_sigma() > options_.lost_sigma; }

WallSlam::Observation WallSlam::prepare(const msgs::wall_observation_t& w, const SensorGeometry& g) const {
  Observation o;
  o.msg = &w;
  o.geometry = g;
  o.z = Eigen::Vector2d(w.rho, w.alpha);
  o.r << w.cov[0], w.cov[1], w.cov[2], w.cov[3];
  o.r(0, 0) += options_.rho_noise_floor * options_.rho_noise_floor;
  o.r(1, 1) += alpha_floor_ * alpha_floor_;
  o.q[0] = Vec2(w.x0, w.y0);
  o.q[1] = Vec2(w.x1, w.y1);
  const Eigen::Vector3d pose = backend_->pose();
  for (int e = 0; e < 2; ++e) {
    o.world[e] = place_point(pose, o.q[e], g).point;
    o.end_real[e] = w.end_real[e];
    o.end_bearing[e] = w.end_bearing[e];
    o.end_var[e] = w.end_var[e];
  }
  return o;
}

void WallSlam::trace(char kind, int feature, const Eigen::VectorXd& nu, const Eigen::MatrixXd& s,
                     bool accepted) const {
  if (!trace_) return;
  UpdateRecord r;
  r.utime = utime_;
  r.kind = kind;
  r.feature = feature;
  r.innovation = nu;
  r.nis = s.rows() > 0 ? nu.dot(s.ldlt().solve(nu)) : 0.0;
  r.accepted = accepted;
  trace_(r);
}

void WallSlam::observe_walls(const msgs::wall_observations_t& scan) {
  utime_ = scan.utime;
  const std::size_t index = static_cast<std::size_t>(stats_.scans++);
  pitch_ = scan.pitch;
  roll_ = scan.roll;
  SensorGeometry g;
  g.mount_x = scan.sensor_pose[0];
  g.mount_y = scan.sensor_pose[1];
  g.mount_z = scan.sensor_pose[2];
  g.mount_yaw = scan.sensor_pose[3];
  g.pitch = scan.pitch;
  g.roll = scan.roll;
  std::vector<Observation> obs;
  for (const auto& w : scan.walls) obs.push_back(prepare(w, g));

  track_relocalisation();
  doubt_pose_refused_by_scan(obs);
  std::vector<WallDecision> decisions;
  std::vector<char> dropped(obs.size(), 0);
  if (replay_) {
    decisions = index < replay_->size() ? (*replay_)[index] : std::vector<WallDecision>(obs.size());
    decisions.resize(obs.size());
    fuse_pieces(obs, decisions);
  } else {
    bring_up_candidates(obs);
    std::vector<int> matched_by(walls_.size(), -1);  // the observation of this scan that matched each wall
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const Observation& o = obs[i];
      if (!removed_.empty() && on_removed_line(o)) {
        dropped[i] = 1;
        ++stats_.removed_observations;
        decisions.push_back({WallDecision::kSkip});
        continue;
      }
      decisions.push_back(associate(o, matched_by));
      WallDecision& d = decisions.back();
      if (d.map_wall >= 0) {
        matched_by[static_cast<std::size_t>(d.map_wall)] = static_cast<int>(i);
        continue;
      }
      if (options_.fuse_pieces) {
        if (const int wall = taken_wall_fitted(o, o.msg->map_id, matched_by); wall >= 0) {
          d = {WallDecision::kSkip};
          d.fused_into = matched_by[static_cast<std::size_t>(wall)];
          continue;
        }
      }
      if (o.msg->map_id >= 0) ++stats_.gate_rejections;
    }
    fuse_pieces(obs, decisions);
    if (options_.joint_compatibility) check_joint_compatibility(obs, decisions);
    require_support(obs, decisions);
  }
  if (record_) {
    record_->resize(index + 1);
    (*record_)[index] = decisions;
  }
  const int64_t updates_before = stats_.wall_updates;
  // Known walls first (in the order seen), then the new ones.
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (decisions[i].map_wall >= 0) {
      MapWall& w = walls_[static_cast<std::size_t>(decisions[i].map_wall)];
      w.seen_height = height_;
      update_wall(w, obs[i]);
    }
  std::vector<int> created(obs.size(), -1);
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (decisions[i].map_wall == WallDecision::kNew) {
      created[i] = add_wall(obs[i], obs, decisions, created);
      if (created[i] >= 0 && options_.right_angle_tolerance_deg > 0) square_up(walls_[static_cast<std::size_t>(created[i])]);
    }
    else if (decisions[i].map_wall == WallDecision::kSkip && !dropped[i]) {
      ++stats_.skipped;
      if (options_.right_angle_tolerance_deg > 0 && options_.right_angle_observations) square_observation(obs[i]);
    }
  }
  if (recovering_ && stats_.wall_updates > updates_before && pinned_by(obs, decisions)) recovering_ = false;
  track_consistency(scan, dropped, decisions, updates_before);
  outcome_.assign(obs.size(), -1);
  for (std::size_t i = 0; i < obs.size(); ++i) outcome_[i] = decisions[i].map_wall >= 0 ? decisions[i].map_wall : created[i];
  // Only from a pose the map agrees with: one that has lost track sees
  // walls through buildings because it places them wrong.
  if (options_.bad_wall_scans > 0 && stats_.wall_updates > updates_before && !relocalising()) judge_seen_through(obs);
}

void WallSlam::update_wall(MapWall& w, const Observation& o) {
  backend_->activate({w.p[0], w.p[1]});
  const Eigen::Vector3d pose = backend_->pose();
  const WallPrediction pred = predict_wall(pose, backend_->point(w.p[0]), backend_->point(w.p[1]), o.geometry);
  if (!pred.valid) return;
  Eigen::Vector2d nu = o.z - pred.z;
  nu.y() = angle_diff(o.z.y(), pred.z.y());
  const Eigen::MatrixXd s = backend_->innovation_cov({w.p[0], w.p[1]}, pred.jacobian, o.r);
  const double nis = nu.dot(s.inverse() * nu);
  // Gated again against the state it is applied to: the scan's earlier
  // updates have moved it since the association was decided.
  if (nis > options_.gate_chi2 || !plausible(nu)) {
    ++stats_.regate_rejections;
    trace('w', w.id, nu, s, false);
    return;
  }
  const bool accepted = backend_->update({w.p[0], w.p[1]}, nu, pred.jacobian, o.r);
  if (accepted) {
    ++stats_.wall_updates;
    stats_.wall_nis_sum += nis;
    if (keep_chain_) chain_.wall({w.id, o.z, o.r, o.geometry});
  } else {
    ++stats_.failed_updates;
  }
  trace('w', w.id, nu, s, accepted);
  ++w.observations;
  if (options_.use_endpoints) update_endpoints(w, o);
  if (options_.extend_walls) extend_ends(w, o);
  rebin(w);
}

void WallSlam::update_endpoints(MapWall& w, const Observation& o) {
  bool used[2] = {false, false};
  for (int e = 0; e < 2; ++e) {
    if (!o.end_real[e]) continue;
    const double seen = o.end_bearing[e];
    const Eigen::Vector3d pose = backend_->pose();
    // The map end this is: the one whose bearing is closer.
    const BearingPrediction ends[2] = {predict_bearing(pose, backend_->point(w.p[0]), o.geometry),
                                       predict_bearing(pose, backend_->point(w.p[1]), o.geometry)};
    const int k = std::abs(angle_diff(seen, ends[0].bearing)) <= std::abs(angle_diff(seen, ends[1].bearing)) ? 0 : 1;
    if (used[k]) continue;
    used[k] = true;
    const BearingPrediction& pred = ends[k];
    Eigen::VectorXd nu(1);
    nu(0) = angle_diff(seen, pred.bearing);
    Eigen::MatrixXd r(1, 1);
    r(0, 0) = o.end_var[e] + alpha_floor_ * alpha_floor_;
    const Eigen::MatrixXd s = backend_->innovation_cov({w.p[k]}, pred.jacobian, r);
    if (nu(0) * nu(0) / s(0, 0) > options_.bearing_gate_chi2) {
      trace('e', w.id, nu, s, false);
      continue;
    }
    const bool accepted = backend_->update({w.p[k]}, nu, pred.jacobian, r);
    if (accepted) {
      ++stats_.endpoint_updates;
      w.real[k] = true;
      if (keep_chain_) chain_.end({w.p[k], seen, r(0, 0), o.geometry});
    }
    trace('e', w.id, nu, s, accepted);
  }
}

void WallSlam::extend_ends(MapWall& w, const Observation& o) {
  // An open end slides out, along the wall, to the furthest point seen.
  const Vec2 p0 = backend_->point(w.p[0]), p1 = backend_->point(w.p[1]);
  const double length = (p1 - p0).norm();
  if (length < 1e-6) return;
  const Vec2 u = (p1 - p0) / length;
  const Eigen::Vector3d pose = backend_->pose();
  double seen_lo = std::numeric_limits<double>::infinity(), seen_hi = -seen_lo;
  for (int e = 0; e < 2; ++e) {
    const double s = u.dot(place_point(pose, o.q[e], o.geometry).point - p0);
    seen_lo = std::min(seen_lo, s);
    seen_hi = std::max(seen_hi, s);
  }
  const double grow = options_.extend_margin;
  // Only an extent that reaches the wall moves its ends: one seen past a
  // gap is another wall in line with it (across a door or a crossing).
  if (seen_lo > length + grow || seen_hi < -grow) return;
  const double lo = std::min(0.0, seen_lo), hi = std::max(length, seen_hi);
  double start = 0;  // where p0 now is, along u from the old p0
  if (!w.real[0] && lo < -grow && point_walls_[w.p[0]].size() == 1) {
    backend_->extend_point(w.p[0], w.p[1], (length - lo) / length);
    start = lo;
    ++stats_.extended_ends;
  }
  if (!w.real[1] && hi > length + grow && point_walls_[w.p[1]].size() == 1) {
    backend_->extend_point(w.p[1], w.p[0], (hi - start) / (length - start));
    ++stats_.extended_ends;
  }
}

int WallSlam::add_wall(const Observation& o, const std::vector<Observation>& all,
                       const std::vector<WallDecision>& decisions, const std::vector<int>& created) {
  const Eigen::Vector3d pose = backend_->pose();
  const auto* m = o.msg;
  // Corners: an end shared with a wall of the map (or one just added).
  int reuse[2] = {-1, -1};
  for (int e = 0; e < 2; ++e) {
    const int j = m->corner_with[e];
    if (m->end_kind[e] != msgs::wall_observation_t::END_CORNER || j < 0 || j >= static_cast<int>(all.size())) continue;
    const int other = decisions[static_cast<std::size_t>(j)].map_wall >= 0 ? decisions[static_cast<std::size_t>(j)].map_wall
                                                                           : created[static_cast<std::size_t>(j)];
    if (other < 0) continue;
    double best = options_.corner_reuse_distance;
    for (int k = 0; k < 2; ++k) {
      const int p = walls_[static_cast<std::size_t>(other)].p[k];
      const double d = (backend_->point(p) - o.world[e]).norm();
      if (d < best) {
        best = d;
        reuse[e] = p;
      }
    }
  }
  if (reuse[0] >= 0 && reuse[0] == reuse[1]) return -1;

  // Scan-plane covariance of the two ends: the line's, plus their positions
  // along it (from the end bearings where real, else unknown).
  const double rho = o.z.x(), alpha = o.z.y();
  const Vec2 n(std::cos(alpha), std::sin(alpha)), t(-std::sin(alpha), std::cos(alpha));
  Eigen::Matrix<double, 4, 2> j_line;
  Eigen::Matrix4d c_scan = Eigen::Matrix4d::Zero();
  for (int e = 0; e < 2; ++e) {
    const double s = t.dot(o.q[e]);
    j_line.block<2, 1>(2 * e, 0) = n;
    j_line.block<2, 1>(2 * e, 1) = rho * t - s * n;
    double sigma = options_.unseen_end_sigma;
    if (m->end_real[e]) {
      const double range = o.q[e].norm();
      const double incidence = std::max(0.2, std::abs(n.dot(o.q[e] / std::max(1e-9, range))));
      sigma = range * std::sqrt(m->end_var[e]) / incidence;
    }
    c_scan.block<2, 2>(2 * e, 2 * e) += sigma * sigma * t * t.transpose();
  }
  c_scan += j_line * o.r * j_line.transpose();

  std::vector<Vec2> means;
  std::vector<int> rows;  // which ends are new
  Eigen::Matrix<double, 4, 3> g_all;
  Eigen::Matrix4d d_all = Eigen::Matrix4d::Zero();
  for (int e = 0; e < 2; ++e) {
    const PointPlacement placed = place_point(pose, o.q[e], o.geometry);
    g_all.middleRows<2>(2 * e) = placed.dpoint_dpose;
    d_all.block<2, 2>(2 * e, 2 * e) = placed.dpoint_dq;
    if (reuse[e] < 0) {
      means.push_back(placed.point);
      rows.push_back(e);
    }
  }
  const Eigen::Matrix4d c_world = d_all * c_scan * d_all.transpose();
  const Eigen::Index k = static_cast<Eigen::Index>(2 * rows.size());
  Eigen::MatrixXd g(k, 3), c(k, k);
  for (std::size_t a = 0; a < rows.size(); ++a) {
    g.middleRows<2>(2 * static_cast<Eigen::Index>(a)) = g_all.middleRows<2>(2 * rows[a]);
    for (std::size_t b = 0; b < rows.size(); ++b)
      c.block<2, 2>(2 * static_cast<Eigen::Index>(a), 2 * static_cast<Eigen::Index>(b)) =
          c_world.block<2, 2>(2 * rows[a], 2 * rows[b]);
  }
  std::vector<int> ids;
  if (!means.empty()) ids = backend_->add_points(means, g, c, options_.init, options_.large_variance);

  MapWall w;
  w.id = static_cast<int>(walls_.size());
  for (int e = 0, next = 0; e < 2; ++e) {
    w.p[e] = reuse[e] >= 0 ? reuse[e] : ids[static_cast<std::size_t>(next++)];
    w.real[e] = m->end_real[e] || reuse[e] >= 0;
    if (reuse[e] >= 0) ++stats_.corners_shared;
    point_walls_[w.p[e]].push_back(w.id);
  }
  w.observations = 1;
  w.created_utime = utime_;
  w.seen_height = height_;
  walls_.push_back(w);
  rebin(w);
  ++stats_.walls_added;
  if (keep_chain_) chain_.wall({w.id, o.z, o.r, o.geometry});
  trace('n', w.id, Eigen::VectorXd(), Eigen::MatrixXd(), true);
  return w.id;
}

void WallSlam::remember_landmark(int point) {
  for (std::size_t k = 0; k < landmark_points_.size(); ++k)
    if (landmark_points_[k] == point) landmark_seen_at_[k] = backend_->point(point);
}

void WallSlam::rebin(const MapWall& w) { grid_.place(w.id, backend_->point(w.p[0]), backend_->point(w.p[1])); }

void WallSlam::observe_landmarks(const msgs::landmark_observations_t& o) {
  utime_ = o.utime;
  const double sx = o.sensor_pose[0], sy = o.sensor_pose[1], syaw = o.sensor_pose[2];
  Eigen::Matrix2d r = Eigen::Vector2d(std::pow(std::max(o.range_std, options_.landmark_range_floor), 2),
                                      std::pow(std::max(o.bearing_std, landmark_bearing_floor_), 2))
                          .asDiagonal();
  for (int i = 0; i < o.n; ++i) {
    const Eigen::Vector2d z(o.range[static_cast<std::size_t>(i)], o.bearing[static_cast<std::size_t>(i)]);
    const int sensor_id = o.id[static_cast<std::size_t>(i)];
    int point = -1;
    if (sensor_id >= 0) {
      if (auto it = landmarks_.find(sensor_id); it != landmarks_.end()) point = it->second;
    } else {
      double best = options_.landmark_gate_chi2;
      std::vector<int> candidates;
      for (std::size_t k = 0; k < landmark_points_.size(); ++k)
        if ((landmark_seen_at_[k] - backend_->pose().head<2>()).norm() <= options_.prior_range)
          candidates.push_back(landmark_points_[k]);
      if (!candidates.empty()) backend_->activate(candidates);
      for (int p : candidates) {
        const auto pred = predict_range_bearing(backend_->pose(), backend_->point(p), sx, sy, syaw);
        Eigen::Vector2d nu(z.x() - pred.z.x(), angle_diff(z.y(), pred.z.y()));
        const Eigen::MatrixXd s = backend_->innovation_cov({p}, pred.jacobian, r);
        const double d = nu.dot(s.inverse() * nu);
        if (d < best) {
          best = d;
          point = p;
        }
      }
    }
    if (point >= 0) {
      backend_->activate({point});
      const auto pred = predict_range_bearing(backend_->pose(), backend_->point(point), sx, sy, syaw);
      Eigen::VectorXd nu(2);
      nu << z.x() - pred.z.x(), angle_diff(z.y(), pred.z.y());
      const Eigen::MatrixXd s_lm = backend_->innovation_cov({point}, pred.jacobian, r);
      const bool accepted = backend_->update({point}, nu, pred.jacobian, r);
      if (accepted) ++stats_.landmark_updates;
      if (accepted && keep_chain_) chain_.landmark({point, z, r, sx, sy, syaw});
      trace('l', point, nu, s_lm, accepted);
      remember_landmark(point);
      continue;
    }
    // A new landmark where the reading says.
    const Eigen::Vector3d pose = backend_->pose();
    const double c = std::cos(pose.z()), s = std::sin(pose.z());
    const Vec2 sensor(pose.x() + c * sx - s * sy, pose.y() + s * sx + c * sy);
    const double phi = pose.z() + syaw + z.y();
    const Vec2 mean = sensor + z.x() * Vec2(std::cos(phi), std::sin(phi));
    Eigen::MatrixXd g(2, 3);
    g << 1, 0, -s * sx - c * sy - z.x() * std::sin(phi), 0, 1, c * sx - s * sy + z.x() * std::cos(phi);
    Eigen::Matrix2d jz;
    jz << std::cos(phi), -z.x() * std::sin(phi), std::sin(phi), z.x() * std::cos(phi);
    const Eigen::MatrixXd cov = jz * r * jz.transpose();
    const int id = backend_->add_points({mean}, g, cov, options_.init, options_.large_variance).front();
    landmark_points_.push_back(id);
    landmark_seen_at_.push_back(mean);
    if (sensor_id >= 0) landmarks_[sensor_id] = id;
    ++stats_.landmarks_added;
    if (keep_chain_) chain_.landmark({id, z, r, sx, sy, syaw});
  }
}

msgs::pose_prior_t WallSlam::prior_message(int64_t utime) {
  // The walls near the robot, chosen by where they were last seen (the same
  // in both filters) and read exactly.
  const std::vector<int> near = grid_.near(backend_->pose().head<2>(), options_.prior_range);
  std::vector<int> points;
  for (int id : near) {
    points.push_back(walls_[static_cast<std::size_t>(id)].p[0]);
    points.push_back(walls_[static_cast<std::size_t>(id)].p[1]);
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (!points.empty()) backend_->activate(points);
  msgs::pose_prior_t m{};
  fill_pose(m, utime);
  const Eigen::Vector3d pose = backend_->pose();
  for (int id : near) {
    const MapWall& w = walls_[static_cast<std::size_t>(id)];
    const Vec2 a = backend_->point(w.p[0]), b = backend_->point(w.p[1]);
    const double d = std::min((a - pose.head<2>()).norm(), (b - pose.head<2>()).norm());
    if (d > options_.prior_range && (0.5 * (a + b) - pose.head<2>()).norm() > options_.prior_range) continue;
    m.wall_id.push_back(id);
    m.x0.push_back(a.x());
    m.y0.push_back(a.y());
    m.x1.push_back(b.x());
    m.y1.push_back(b.y());
  }
  m.nwalls = static_cast<int32_t>(m.wall_id.size());
  return m;
}

SmootherMap WallSlam::smoother_map() {
  SmootherMap map;
  for (const MapWall& w : walls_) {
    if (w.removed) continue;
    const std::vector<int> ids = {w.p[0], w.p[1]};
    backend_->activate(ids);
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(4, 7);
    h.rightCols<4>().setIdentity();
    SmootherMap::Wall entry;
    entry.p0 = w.p[0];
    entry.p1 = w.p[1];
    entry.a = backend_->point(w.p[0]);
    entry.b = backend_->point(w.p[1]);
    entry.cov = backend_->innovation_cov(ids, h, Eigen::MatrixXd::Zero(4, 4));
    map.walls.emplace(w.id, entry);
  }
  for (int id : backend_->point_ids()) map.points.emplace(id, SmootherMap::Point{backend_->point(id), backend_->point_cov(id)});
  return map;
}

std::vector<msgs::pose_t> WallSlam::smoothed_poses(const SmootherOptions& options, SmoothedTrajectory* summary) {
  std::vector<msgs::pose_t> out;
  if (!keep_chain_ || chain_.empty()) return out;
  const std::vector<ScanStep> steps = chain_.steps({backend_->pose(), backend_->pose_cov(), lost()});
  SmoothedTrajectory t = smooth_trajectory(steps, chain_.prior(), chain_.prior_cov(), smoother_map(), options);
  for (std::size_t k = 0; k < steps.size() && k < t.poses.size(); ++k) {
    msgs::pose_t m{};
    m.utime = steps[k].utime;
    m.x = t.poses[k].x();
    m.y = t.poses[k].y();
    m.theta = t.poses[k].z();
    // The filter's own covariance at that scan: an upper bound of the
    // smoothed pose's (the smoothing holds the map fixed, and the map's own
    // error, common to every pose that saw it, is not in its marginals).
    for (int i = 0; i < 9; ++i) m.cov[i] = steps[k].estimate_cov(i / 3, i % 3);
    m.pitch = steps[k].pitch;
    m.roll = steps[k].roll;
    m.status = steps[k].lost ? msgs::pose_t::STATUS_LOST : msgs::pose_t::STATUS_OK;
    out.push_back(m);
  }
  if (summary) *summary = std::move(t);
  return out;
}

msgs::pose_t WallSlam::pose_message(int64_t utime) const {
  msgs::pose_t m{};
  fill_pose(m, utime);
  m.status = lost() ? msgs::pose_t::STATUS_LOST : msgs::pose_t::STATUS_OK;
  return m;
}

msgs::map_t WallSlam::map_message(int64_t utime) const {
  msgs::map_t m{};
  m.utime = utime;
  m.complete = backend_->complete() ? 1 : 0;
  m.chain_depth = backend_->chain_depth();
  m.global_updates = backend_->global_updates();
  std::unordered_map<int, bool> is_landmark;
  for (int p : landmark_points_) is_landmark[p] = true;
  std::unordered_map<int, int> landmark_label;  // point id -> sensor id
  for (const auto& [sensor_id, point] : landmarks_) landmark_label[point] = sensor_id;
  for (int id : backend_->point_ids()) {
    msgs::map_point_t p{};
    p.id = id;
    const Vec2 x = backend_->point(id);
    const Eigen::Matrix2d c = backend_->point_cov(id);
    p.x = x.x();
    p.y = x.y();
    p.cov[0] = c(0, 0);
    p.cov[1] = c(0, 1);
    p.cov[2] = c(1, 1);
    p.kind = is_landmark.count(id) ? msgs::map_point_t::KIND_LANDMARK : msgs::map_point_t::KIND_WALL_END;
    auto label = landmark_label.find(id);
    p.label = label == landmark_label.end() ? -1 : label->second;
    p.level = backend_->point_level(id);
    m.points.push_back(p);
  }
  m.npoints = static_cast<int32_t>(m.points.size());
  for (const auto& w : walls_) {
    if (w.removed) continue;
    msgs::map_wall_t mw{};
    mw.id = w.id;
    mw.p0 = w.p[0];
    mw.p1 = w.p[1];
    mw.end_real[0] = w.real[0];
    mw.end_real[1] = w.real[1];
    mw.observations = w.observations;
    m.walls.push_back(mw);
  }
  m.nwalls = static_cast<int32_t>(m.walls.size());
  for (const RemovedWall& r : removed_) {
    msgs::removed_wall_t mr{};
    mr.id = r.id;
    mr.x0 = r.a.x();
    mr.y0 = r.a.y();
    mr.x1 = r.b.x();
    mr.y1 = r.b.y();
    mr.utime = r.utime;
    m.removed.push_back(mr);
  }
  m.nremoved = static_cast<int32_t>(m.removed.size());
  return m;
}

}  // namespace wallslam::filters
