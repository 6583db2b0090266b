#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>

#include "wall_slam.hpp"
#include "wallslam/geometry/angles.hpp"

// Walls that are not there: a map wall is judged by what the laser sees
// beyond it. A parked bus that drives off, a fence the laser mostly passes
// through, the crest of a slope that looked like a wall: in each, walls
// further away are later seen right through the mapped one. A real wall
// hides what is behind it (an open door lets a little through, which the
// count against the wall's own sightings outweighs).

namespace wallslam::filters {

namespace {

// Points along an observed extent, in the world.
constexpr int kSamples = 5;

// Where the segment p -> q crosses the segment a -> b: (t along p->q,
// u along a->b), or nothing.
std::optional<Eigen::Vector2d> crossing(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 r = q - p, s = b - a;
  const double den = r.x() * s.y() - r.y() * s.x();
  if (std::abs(den) < 1e-12) return std::nullopt;
  const Vec2 ap = a - p;
  const double t = (ap.x() * s.y() - ap.y() * s.x()) / den;
  const double u = (ap.x() * r.y() - ap.y() * r.x()) / den;
  if (t <= 0 || t >= 1 || u <= 0 || u >= 1) return std::nullopt;
  return Eigen::Vector2d(t, u);
}

}  // namespace

constexpr int kBins = 32;

uint32_t WallSlam::seen_through(const MapWall& w, const Vec2& sensor, const std::vector<Vec2>& beyond,
                                const std::vector<double>& rise) const {
  const Vec2 a = backend_->point(w.p[0]), b = backend_->point(w.p[1]);
  const double length = (b - a).norm(), margin = options_.see_through_margin;
  if (length <= 2 * margin) return 0;
  // The wall's normal pointing away from the sensor: how far a point lies
  // behind the wall is measured across the wall, not along the ray (a
  // point a few centimetres behind it, seen at a grazing angle, lies a
  // metre beyond along its ray: the wall itself seen a little off).
  Vec2 away(a.y() - b.y(), b.x() - a.x());
  away /= length;
  if (away.dot(sensor - a) > 0) away = -away;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < beyond.size(); ++k) {
    const Vec2& q = beyond[k];
    const auto c = crossing(sensor, q, a, b);
    if (!c) continue;
    const double along = c->y() * length, behind = away.dot(q - a);
    if (along <= margin || along >= length - margin || behind <= margin) continue;
    if (std::abs(c->x() * rise[k]) > options_.see_through_max_rise) continue;
    lo = std::min(lo, along);
    hi = std::max(hi, along);
  }
  // Through a stretch of it wider than a door (an open door in a real wall
  // lets the laser see the room behind), or most of a shorter wall.
  if (hi - lo < std::min(options_.see_through_width, 0.6 * (length - 2 * margin))) return 0;
  const int first = std::clamp(static_cast<int>(lo / length * kBins), 0, kBins - 1);
  const int last = std::clamp(static_cast<int>(hi / length * kBins), 0, kBins - 1);
  uint32_t bins = 0;
  for (int k = first; k <= last; ++k) bins |= 1u << k;
  return bins;
}

double WallSlam::through_share(const MapWall& w) const {
  const double length = (backend_->point(w.p[1]) - backend_->point(w.p[0])).norm();
  const double inner = length - 2 * options_.see_through_margin;
  if (inner <= 0) return 0;
  return std::min(1.0, std::popcount(w.through_bins) * length / kBins / inner);
}

void WallSlam::judge_seen_through(const std::vector<Observation>& obs) {
  const Eigen::Vector3d pose = backend_->pose();
  std::vector<char> seen(walls_.size(), 0);
  std::vector<uint32_t> through(walls_.size(), 0);
  for (int id : outcome_)
    if (id >= 0) seen[static_cast<std::size_t>(id)] = 1;
  // The walls of the prior (chosen alike in both filters, and current).
  const std::vector<int> near = grid_.near(pose.head<2>(), options_.prior_range);
  std::vector<int> points;
  for (int id : near)
    for (int p : walls_[static_cast<std::size_t>(id)].p) points.push_back(p);
  if (!points.empty()) backend_->activate(points);
  for (const Observation& o : obs) {
    const Vec2 sensor = place_point(pose, Vec2::Zero(), o.geometry).point;
    const double c = std::cos(o.geometry.mount_yaw), s = std::sin(o.geometry.mount_yaw);
    const double sp = std::sin(o.geometry.pitch), sr = std::sin(o.geometry.roll);
    std::vector<Vec2> beyond;
    std::vector<double> rise;
    for (int k = 0; k < kSamples; ++k) {
      const double f = static_cast<double>(k) / (kSamples - 1);
      const Vec2 q = (1 - f) * o.q[0] + f * o.q[1];
      beyond.push_back(place_point(pose, q, o.geometry).point);
      // Robot frame: nose-down pitch lowers the rays ahead, roll lifts those to the left.
      const Vec2 r(c * q.x() - s * q.y(), s * q.x() + c * q.y());
      rise.push_back(-sp * r.x() + sr * r.y());
    }
    for (int id : near) {
      const auto i = static_cast<std::size_t>(id);
      if (seen[i] || through[i] || walls_[i].bad) continue;
      if (std::abs(height_ - walls_[i].seen_height) > options_.see_through_max_rise) continue;
      through[i] |= seen_through(walls_[i], sensor, beyond, rise);
    }
  }
  // Only the walls this scan saw or looked past have anything to count.
  std::vector<int> touched = near;
  for (int id : outcome_)
    if (id >= 0) touched.push_back(id);
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  for (int id : touched) {
    const auto i = static_cast<std::size_t>(id);
    MapWall& w = walls_[i];
    if (seen[i] && w.seen_through > 0) ++w.seen_since_through;
    if (!through[i]) continue;
    ++w.seen_through;
    w.through_bins |= through[i];
    ++stats_.seen_through;
    if (w.seen_through >= options_.bad_wall_scans && w.seen_through > w.seen_since_through &&
        through_share(w) >= options_.see_through_share) {
      w.bad = true;
      bad_.push_back(w.id);
      ++stats_.bad_walls;
    }
  }
}

std::vector<int> WallSlam::bad_walls() const {
  std::vector<int> out;
  for (int id : bad_)
    if (!walls_[static_cast<std::size_t>(id)].removed) out.push_back(id);
  std::sort(out.begin(), out.end());
  return out;
}

RemovedWall WallSlam::removal_of(int id) const {
  const MapWall& w = walls_.at(static_cast<std::size_t>(id));
  return {id, backend_->point(w.p[0]), backend_->point(w.p[1]), utime_};
}

void WallSlam::remove_wall(int id) {
  removed_.push_back(removal_of(id));
  walls_.at(static_cast<std::size_t>(id)).removed = true;
  grid_.remove(id);
}

bool WallSlam::on_removed_line(const Observation& o) const {
  for (const RemovedWall& r : removed_) {
    const Vec2 d = r.b - r.a;
    const double length = d.norm();
    if (length < 1e-9) continue;
    const Vec2 u = d / length, n(-u.y(), u.x());
    bool close = true;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec2& e : o.world) {
      close = close && std::abs(n.dot(e - r.a)) <= options_.removed_wall_distance;
      lo = std::min(lo, u.dot(e - r.a));
      hi = std::max(hi, u.dot(e - r.a));
    }
    if (close && hi > 0 && lo < length) return true;
  }
  return false;
}

}  // namespace wallslam::filters
