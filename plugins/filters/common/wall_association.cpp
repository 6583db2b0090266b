#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "chi_square.hpp"
#include "wall_slam.hpp"
#include "wallslam/geometry/angles.hpp"

// How the walls of a scan are matched with the map, and when a match is
// not to be trusted: the plausibility bounds, ambiguity, joint
// compatibility, and the support an uncertain pose needs.

namespace wallslam::filters {

namespace msgs = core::msgs;
using geometry::angle_diff;

std::optional<WallSlam::WallFit> WallSlam::fit(const Observation& o, const MapWall& w) {
  // Exact estimates (the compressed filter brings the points up first), so
  // that both filters gate alike.
  backend_->activate({w.p[0], w.p[1]});
  const Eigen::Vector3d pose = backend_->pose();
  const Vec2 p0 = backend_->point(w.p[0]), p1 = backend_->point(w.p[1]);
  WallFit f;
  f.prediction = predict_wall(pose, p0, p1, o.geometry);
  const WallPrediction& pred = f.prediction;
  if (!pred.valid) return std::nullopt;
  // The observed extent must lie on (or near) the map wall's extent.
  const Vec2 t(-std::sin(o.z.y()), std::cos(o.z.y()));
  const double m0 = t.dot(pred.image[0]), m1 = t.dot(pred.image[1]);
  const double o0 = t.dot(o.q[0]), o1 = t.dot(o.q[1]);
  const double gap = std::max(std::min(o0, o1) - std::max(m0, m1), std::min(m0, m1) - std::max(o0, o1));
  if (gap > options_.association_overlap) return std::nullopt;
  f.nu = o.z - pred.z;
  f.nu.y() = angle_diff(o.z.y(), pred.z.y());
  if (!plausible(f.nu)) return std::nullopt;
  f.s = backend_->innovation_cov({w.p[0], w.p[1]}, pred.jacobian, o.r);
  f.nis = f.nu.dot(f.s.inverse() * f.nu);
  return f;
}

std::optional<double> WallSlam::distance(const Observation& o, const MapWall& w) {
  if (const auto f = fit(o, w)) return f->nis;
  return std::nullopt;
}

bool WallSlam::plausible(const Eigen::Vector2d& nu) const {
  return std::abs(nu.x()) <= options_.max_innovation_m && std::abs(nu.y()) <= max_innovation_angle_;
}

WallDecision WallSlam::associate(const Observation& o, const std::vector<int>& matched_by) {
  const int proposed = o.msg->map_id;
  if (proposed >= 0 && proposed < static_cast<int>(walls_.size()) && matched_by[static_cast<std::size_t>(proposed)] < 0 &&
      !walls_[static_cast<std::size_t>(proposed)].removed) {
    const auto d = distance(o, walls_[static_cast<std::size_t>(proposed)]);
    if (d && *d <= options_.gate_chi2) return {proposed};
  }
  // Nearest neighbour among the other walls around the observation.
  int best = -1, inside = 0;
  double best_d = options_.gate_chi2;
  for (int id : o.candidates) {
    if (id == proposed || matched_by[static_cast<std::size_t>(id)] >= 0) continue;
    const auto d = distance(o, walls_[static_cast<std::size_t>(id)]);
    if (!d || *d > options_.gate_chi2) continue;
    ++inside;
    if (*d <= best_d) {
      best_d = *d;
      best = id;
    }
  }
  if (inside > 1 && options_.skip_ambiguous) {
    ++stats_.ambiguous;
    return {WallDecision::kSkip};
  }
  if (best >= 0) return {best};
  if (o.msg->is_new_wall && may_map() && (o.q[1] - o.q[0]).norm() >= options_.min_new_wall_length)
    return {WallDecision::kNew};
  return {WallDecision::kSkip};
}

int WallSlam::taken_wall_fitted(const Observation& o, int proposed, const std::vector<int>& matched_by) {
  // The wall the extractor proposed first, then any near the observation.
  auto fits = [&](int id) {
    if (id < 0 || id >= static_cast<int>(walls_.size()) || matched_by[static_cast<std::size_t>(id)] < 0) return false;
    const auto d = distance(o, walls_[static_cast<std::size_t>(id)]);
    return d && *d <= options_.gate_chi2;
  };
  if (fits(proposed)) return proposed;
  for (int id : o.candidates)
    if (id != proposed && fits(id)) return id;
  return -1;
}

std::vector<int> WallSlam::walls_near(const Observation& o) const {
  // The observed extent and 10 m around it: a wall the pose's error may
  // have moved that far still fits the gate.
  return grid_.near(0.5 * (o.world[0] + o.world[1]), 0.5 * (o.world[1] - o.world[0]).norm() + 10.0);
}

void WallSlam::bring_up_candidates(std::vector<Observation>& obs) {
  std::vector<int> points;
  const auto add = [&](int id) {
    if (id < 0 || id >= static_cast<int>(walls_.size())) return;
    const MapWall& w = walls_[static_cast<std::size_t>(id)];
    if (w.removed) return;
    points.push_back(w.p[0]);
    points.push_back(w.p[1]);
  };
  for (Observation& o : obs) {
    o.candidates = walls_near(o);
    add(o.msg->map_id);
    for (int id : o.candidates) add(id);
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (!points.empty()) backend_->activate(points);
}

void WallSlam::fuse_pieces(std::vector<Observation>& obs, const std::vector<WallDecision>& decisions) {
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const int k = decisions[i].fused_into;
    if (k < 0 || static_cast<std::size_t>(k) >= obs.size()) continue;
    Observation& into = obs[static_cast<std::size_t>(k)];
    const Observation& piece = obs[i];
    // One line measured twice, independently: the information adds.
    Eigen::Vector2d z = piece.z;
    z.y() = into.z.y() + angle_diff(piece.z.y(), into.z.y());
    const Eigen::Matrix2d a = into.r.inverse(), b = piece.r.inverse();
    into.r = (a + b).inverse();
    into.z = into.r * (a * into.z + b * z);
    into.z.y() = geometry::wrap_angle(into.z.y());
    // Its extent: the outer ends of the two (a door's frames are not the wall's ends).
    const Vec2 t(-std::sin(into.z.y()), std::cos(into.z.y()));
    const double dir = t.dot(into.q[1] - into.q[0]) >= 0 ? 1.0 : -1.0;
    for (int e = 0; e < 2; ++e) {
      const double sign = e == 0 ? -dir : dir;  // end 0 lies at the low end along t * dir
      for (int f = 0; f < 2; ++f)
        if (sign * t.dot(piece.q[f]) > sign * t.dot(into.q[e])) {
          into.q[e] = piece.q[f];
          into.world[e] = piece.world[f];
          into.end_real[e] = piece.end_real[f];
          into.end_bearing[e] = piece.end_bearing[f];
          into.end_var[e] = piece.end_var[f];
        }
    }
    ++stats_.fused_pieces;
  }
}

namespace {

std::vector<std::size_t> associated(const std::vector<WallDecision>& decisions) {
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < decisions.size(); ++i)
    if (decisions[i].map_wall >= 0) used.push_back(i);
  return used;
}

}  // namespace

WallSlam::JointFit WallSlam::joint_fit(const std::vector<std::pair<const Observation*, int>>& matches) {
  JointFit f;
  std::vector<int>& ids = f.points;
  for (const auto& [o, wall] : matches)
    for (int p : walls_[static_cast<std::size_t>(wall)].p)
      if (std::find(ids.begin(), ids.end(), p) == ids.end()) ids.push_back(p);
  backend_->activate(ids);
  const Eigen::Vector3d pose = backend_->pose();
  const Eigen::Index n = static_cast<Eigen::Index>(matches.size());
  f.h = Eigen::MatrixXd::Zero(2 * n, 3 + 2 * static_cast<Eigen::Index>(ids.size()));
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  f.nu.resize(2 * n);
  f.nis.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Observation& o = *matches[static_cast<std::size_t>(k)].first;
    const MapWall& w = walls_[static_cast<std::size_t>(matches[static_cast<std::size_t>(k)].second)];
    const WallPrediction pred = predict_wall(pose, backend_->point(w.p[0]), backend_->point(w.p[1]), o.geometry);
    Eigen::Vector2d e = o.z - pred.z;
    e.y() = angle_diff(o.z.y(), pred.z.y());
    f.nu.segment<2>(2 * k) = e;
    f.h.block<2, 3>(2 * k, 0) = pred.jacobian.leftCols<3>();
    for (int end = 0; end < 2; ++end) {
      const auto col = 3 + 2 * (std::find(ids.begin(), ids.end(), w.p[end]) - ids.begin());
      f.h.block<2, 2>(2 * k, col) += pred.jacobian.block<2, 2>(0, 3 + 2 * end);
    }
    r.block<2, 2>(2 * k, 2 * k) = o.r;
    const Eigen::MatrixXd s = backend_->innovation_cov({w.p[0], w.p[1]}, pred.jacobian, o.r);
    f.nis(k) = e.dot(s.ldlt().solve(e));
  }
  f.s = backend_->innovation_cov(ids, f.h, r);
  return f;
}

void WallSlam::check_joint_compatibility(const std::vector<Observation>& obs, std::vector<WallDecision>& decisions) {
  // Bounded: one observation dropped per round, at most one round per
  // association.
  for (std::vector<std::size_t> used = associated(decisions); used.size() >= 2; used = associated(decisions)) {
    std::vector<std::pair<const Observation*, int>> matches;
    for (std::size_t i : used) matches.emplace_back(&obs[i], decisions[i].map_wall);
    const JointFit f = joint_fit(matches);
    if (f.nu.dot(f.s.ldlt().solve(f.nu)) <= chi2_999(static_cast<int>(f.nu.size()))) return;
    Eigen::Index worst = 0;
    f.nis.maxCoeff(&worst);
    decisions[used[static_cast<std::size_t>(worst)]] = {WallDecision::kSkip};
    ++stats_.joint_rejections;
  }
}

bool WallSlam::relocalising() const {
  return (position_sigma() > options_.relocalise_sigma || recovering_) && !relocalise_given_up_;
}

void WallSlam::track_relocalisation() {
  if (position_sigma() <= options_.relocalise_sigma && !recovering_) {
    relocalising_since_ = -1;
    relocalise_given_up_ = false;
    return;
  }
  if (relocalise_given_up_ || options_.relocalise_patience_s <= 0) return;
  if (relocalising_since_ < 0) relocalising_since_ = utime_;
  if (static_cast<double>(utime_ - relocalising_since_) > options_.relocalise_patience_s * 1e6) {
    relocalise_given_up_ = true;
    recovering_ = false;
    ++stats_.relocalise_given_up;
  }
}

bool WallSlam::across(const std::vector<double>& normals) const {
  const double min_angle = geometry::deg2rad(options_.relocalise_min_angle_deg);
  for (std::size_t a = 0; a < normals.size(); ++a)
    for (std::size_t b = a + 1; b < normals.size(); ++b)
      if (std::abs(angle_diff(normals[a], normals[b])) >= min_angle) return true;
  return false;
}

void WallSlam::track_consistency(const msgs::wall_observations_t& scan, const std::vector<char>& dropped,
                                 const std::vector<WallDecision>& decisions, int64_t updates_before) {
  // Doubted up to relocalise_sigma, the guard is on in full already and
  // holds matches back itself; below it, a pose still unfound is doubted more.
  if (options_.diverged_scans <= 0 || (position_sigma() > options_.relocalise_sigma && !relocalise_given_up_)) {
    inconsistent_scans_ = 0;
    return;
  }
  // Two proposed walls whose normals (from the laser) differ by at least
  // relocalise_min_angle_deg: walls at an angle, or on both sides (a
  // corridor). When those all fail it is the pose; lines on one side that
  // all fail may be bad features (the face of a slope seen at another
  // range from another tilt).
  std::vector<double> normals;
  for (std::size_t i = 0; i < scan.walls.size(); ++i)
    if (!dropped[i] && scan.walls[i].map_id >= 0) normals.push_back(scan.walls[i].alpha);
  const bool proposed_across = across(normals);
  // Walls that fitted and were held back (a corridor's, while relocalising)
  // say the pose is where it is thought to be, if not yet pinned.
  const bool held = std::any_of(decisions.begin(), decisions.end(), [](const WallDecision& d) { return d.held; });
  if (stats_.wall_updates > updates_before) {
    inconsistent_scans_ = 0;
    divergence_streak_ = 0;
  } else if (held) {
    inconsistent_scans_ = 0;
  } else if (proposed_across) {
    ++inconsistent_scans_;
  }
  if (inconsistent_scans_ < options_.diverged_scans) return;
  ++stats_.divergences;
  inconsistent_scans_ = 0;
  // The smallest doubt first: a pose a few decimetres off finds its walls
  // again and the map goes on; one that is not is doubted more, up to the
  // relocalisation guard. (At relocalise_sigma at once, a pose 5 cm uncertain
  // on DP-SLAM's loop was made 3 m uncertain, and stayed so along its
  // corridor for 30 s.)
  const double r = std::min(options_.diverged_position_sigma * std::pow(2.0, divergence_streak_++),
                            options_.relocalise_sigma);
  const double h = geometry::deg2rad(options_.diverged_heading_sigma_deg);
  grow_pose_doubt(r, h);
  // However small the doubt, the pose is found again as an uncertain one
  // is: by two walls at an angle, with new walls held back (at half a metre
  // of doubt and no more care, a mock town run took the walls of the next
  // street for its own, judged a right wall seen through, and ended 1 m off).
  recovering_ = true;
}

bool WallSlam::pinned_by(const std::vector<Observation>& obs, const std::vector<WallDecision>& decisions) const {
  const std::vector<std::size_t> used = associated(decisions);
  const double min_angle = geometry::deg2rad(options_.relocalise_min_angle_deg);
  for (std::size_t a = 0; a < used.size(); ++a)
    for (std::size_t b = a + 1; b < used.size(); ++b) {
      // Lines: angles modulo pi.
      const double d = std::abs(angle_diff(2 * obs[used[a]].z.y(), 2 * obs[used[b]].z.y())) / 2;
      if (d >= min_angle) return true;
    }
  return false;
}

void WallSlam::require_support(const std::vector<Observation>& obs, std::vector<WallDecision>& decisions) {
  if (!relocalising()) return;
  // Nor does it start walls: placed from a pose this uncertain they would
  // cross the buildings once the pose is found again.
  for (auto& d : decisions)
    if (d.map_wall == WallDecision::kNew) {
      d = {WallDecision::kSkip};
      ++stats_.walls_held_back;
    }
  if (pinned_by(obs, decisions)) return;
  const std::vector<std::size_t> used = associated(decisions);
  if (used.empty()) return;
  for (std::size_t i : used) decisions[i] = {WallDecision::kSkip, true};
  ++stats_.unsupported_scans;
}

}  // namespace wallslam::filters
