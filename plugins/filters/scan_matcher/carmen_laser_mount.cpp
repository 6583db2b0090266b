#include "carmen_laser_mount.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/pose2.hpp"

namespace wallslam::filters {

namespace msgs = core::msgs;

namespace {

bool is_front_laser(const std::string& source) {
  return source == "FLASER" || source == "RAWLASER1" || source == "ROBOTLASER1" || source == "Laser";
}

// The odometry's pose at a time, interpolated between the readings around
// it (held before the first and after the last).
class OdometryTrack {
 public:
  explicit OdometryTrack(const std::vector<carmen::Event>& events) {
    for (const auto& e : events)
      if (const auto* o = std::get_if<msgs::odometry_t>(&e.message)) readings_.push_back(*o);
  }
  bool empty() const { return readings_.empty(); }
  geometry::Pose2 at(int64_t utime) const {
    auto after = std::lower_bound(readings_.begin(), readings_.end(), utime,
                                  [](const msgs::odometry_t& o, int64_t t) { return o.utime < t; });
    if (after == readings_.begin()) return pose(*after);
    if (after == readings_.end()) return pose(readings_.back());
    const auto& b = *after;
    const auto& a = *(after - 1);
    const double f = b.utime > a.utime ? static_cast<double>(utime - a.utime) / static_cast<double>(b.utime - a.utime) : 1.0;
    return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * geometry::angle_diff(b.theta, a.theta)};
  }

 private:
  static geometry::Pose2 pose(const msgs::odometry_t& o) { return {o.x, o.y, o.theta}; }
  std::vector<msgs::odometry_t> readings_;
};

// The scan's returns in the laser's frame, in beam order.
std::vector<Eigen::Vector2d> laser_points(const msgs::laser_scan_t& s) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < s.nranges; ++i) {
    const double r = s.ranges[static_cast<std::size_t>(i)];
    if (!std::isfinite(r) || r <= s.range_min || r >= s.range_max) continue;
    const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
    out.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return out;
}

}  // namespace

UnstatedMount place_unstated_laser(carmen::Timeline& timeline, const LaserMountOptions& options) {
  UnstatedMount out;
  std::vector<msgs::laser_scan_t*> scans;
  for (auto& e : timeline.events)
    if (auto* s = std::get_if<msgs::laser_scan_t>(&e.message); s && !e.mount_stated && is_front_laser(e.source))
      scans.push_back(s);
  out.scans = static_cast<int>(scans.size());
  const OdometryTrack odometry(timeline.events);
  if (scans.size() < 2 || odometry.empty()) return out;
  std::vector<TurnPair> pairs;
  geometry::Pose2 before = odometry.at(scans.front()->utime);
  for (std::size_t k = 1; k < scans.size(); ++k) {
    const geometry::Pose2 now = odometry.at(scans[k]->utime);
    const geometry::Pose2 d = now.relative_to(before);
    before = now;
    const Eigen::Vector3d motion(d.x, d.y, d.theta);
    if (!is_turn_in_place(motion, options)) continue;
    pairs.push_back({laser_points(*scans[k - 1]), laser_points(*scans[k]), motion});
  }
  out.turns = static_cast<int>(pairs.size());
  out.estimate = estimate_laser_mount(pairs, options);
  if (!out.estimate.significant) return out;
  for (msgs::laser_scan_t* s : scans) {
    s->sensor_pose[0] = out.estimate.offset.x();
    s->sensor_pose[1] = out.estimate.offset.y();
  }
  out.applied = true;
  return out;
}

std::string describe(const UnstatedMount& m) {
  char text[400];
  const LaserMountEstimate& e = m.estimate;
  if (m.turns == 0 || e.used == 0) {
    std::snprintf(text, sizeof text,
                  "the log does not place its laser, and %d turns in place (%d matched) are too few to: taken to sit "
                  "on the turning axis",
                  m.turns, e.pairs);
  } else {
    std::snprintf(text, sizeof text,
                  "the log does not place its laser; %d of %d turns in place put it %.3f m ahead of the turning axis "
                  "and %.3f m to the left (sigma %.3f, %.3f m; residual %.3f m): %s",
                  e.used, m.turns, e.offset.x(), e.offset.y(), e.sigma.x(), e.sigma.y(), e.rms_residual,
                  m.applied ? "used" : "not clearly off the axis, taken to sit on it");
  }
  return text;
}

}  // namespace wallslam::filters
