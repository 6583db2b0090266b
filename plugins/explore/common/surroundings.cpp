#include "surroundings.hpp"

#include <cmath>

#include "fat_scan.hpp"
#include "wallslam/geometry/tilt.hpp"

namespace wallslam::explore {

namespace msgs = core::msgs;

Surroundings::Surroundings(const SurroundingsOptions& o)
    : o_(o), laser_(o.laser_range), sonar_(o.sonar_range), grid_(o.grid_area, o.grid) {}

void Surroundings::hold_scan(const msgs::laser_scan_t& m) {
  scans_[m.utime] = m;
  while (scans_.size() > 20) scans_.erase(scans_.begin());
}

void Surroundings::insert_sonar(const msgs::sonar_ring_t& m) {
  mark_sonar_echoes(m);
  // Each sonar's cone now holds its echo or nothing: echoes are replaced,
  // not piled up. Within the body's reach, the cone as the sonar sees it
  // (cleared by bearing from the robot's centre, a bench a corner sonar had
  // seen was forgotten once it lay beside that sonar, and the turn on the
  // spot swept the body's corner into it: lab, frontier, seed 6).
  for (int i = 0; i < m.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double r = m.ranges[k];
    const bool echo = std::isfinite(r) && r > 0 && r < m.range_max;
    const Pose2 mount{m.sensor_x[k], m.sensor_y[k], m.sensor_yaw[k]};
    const double reach = echo ? r : static_cast<double>(m.range_max);
    const Vec2 tip = mount.transform({reach, 0.0});
    sonar_.replace_cone(mount.position(), mount.theta, 0.5 * m.cone_angle, reach,
                        echo ? std::optional<Vec2>(tip) : std::nullopt, o_.body_reach);
  }
}

void Surroundings::mark_sonar_echoes(const msgs::sonar_ring_t& m) {
  // Echoes mark the grid where they come from (at the latest pose): what
  // only the sonar sees, below the laser, is then planned around too.
  if (!last_pose_) return;
  std::vector<Beam> echoes;
  for (int i = 0; i < m.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double r = m.ranges[k];
    if (!std::isfinite(r) || r <= 0 || r >= m.range_max) continue;
    const Pose2 mount{m.sensor_x[k], m.sensor_y[k], m.sensor_yaw[k]};
    const Vec2 at = last_pose_->transform(mount.transform({r, 0.0}));
    echoes.push_back({at, at, true});
  }
  grid_.insert(echoes);
}

void Surroundings::observe_pose(const Pose2& pose, const msgs::pose_t& m) {
  if (last_pose_) {
    const Pose2 delta = pose.relative_to(*last_pose_);
    laser_.move(delta);
    sonar_.move(delta);
  }
  last_pose_ = pose;
  grid_.mark_driven(pose.position());
  if (auto it = scans_.find(m.utime); it != scans_.end()) {
    insert_scan(pose, m, it->second);
    scans_.erase(scans_.begin(), std::next(it));
  }
}

void Surroundings::insert_scan(const Pose2& pose, const msgs::pose_t& m, const msgs::laser_scan_t& s) {
  const Pose2 mount{s.sensor_pose[0], s.sensor_pose[1], s.sensor_pose[3]};
  // Returns at the height of the ground under the robot (gravity frame)
  // are the tilted laser plane meeting the terrain, not obstacles.
  // The laser's own height above the ground, tilted with the robot.
  const double laser_height = s.sensor_pose[2] * std::cos(m.pitch) * std::cos(m.roll);
  std::vector<Vec2> pts;
  std::vector<Beam> beams;
  const Vec2 laser_world = pose.transform(mount.position());
  int ground = 0;
  for (int i = 0; i < s.nranges; ++i) {
    const double r = s.ranges[static_cast<std::size_t>(i)];
    if (std::isnan(r) || r <= s.range_min) continue;
    const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
    const bool returned = std::isfinite(r) && r < s.range_max;
    const double reach = returned ? r : static_cast<double>(s.range_max);
    const Vec2 p = mount.transform({reach * std::cos(a), reach * std::sin(a)});
    const bool is_ground =
        returned && laser_height + geometry::plane_height(p.x(), p.y(), m.pitch, m.roll) < o_.ground_clearance;
    ground += is_ground;
    beams.push_back({laser_world, pose.transform(p), returned && !is_ground});
    if (returned && !is_ground) pts.push_back(p);
  }
  grid_.insert(beams);
  ground_returns_ += ground;
  const double a0 = s.angle_min + mount.theta, a1 = a0 + (s.nranges - 1) * static_cast<double>(s.angle_increment);
  laser_.replace(a0, a1, pts);
}

std::vector<Vec2> Surroundings::obstacles() const {
  std::vector<Vec2> all = laser_.points();
  const auto s = sonar_.points();
  all.insert(all.end(), s.begin(), s.end());
  return all;
}

std::vector<double> Surroundings::fat_scans_around() const { return fat_scans_around(o_.fat_width); }

std::vector<double> Surroundings::fat_scans_around(double width) const {
  return fat_scans(obstacles(), width, o_.fat_length, fat_step_);
}

}  // namespace wallslam::explore
