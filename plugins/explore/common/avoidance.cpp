#include "avoidance.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace wallslam::explore {

double Avoidance::goal_pull() const {
  // A wall at distance d seen by beams every `beam_spacing`: the normal
  // components sum to (1/spacing) * integral of cos^2(phi)/d over the half
  // circle = (pi/2) / (spacing d).
  return o_.laser_weight * (M_PI / 2) / (o_.beam_spacing * o_.shell_radius);
}

Vec2 Avoidance::push(const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar) const {
  Vec2 f = Vec2::Zero();
  auto add = [&](const std::vector<Vec2>& points, double weight) {
    for (const auto& p : points) {
      const double r = p.norm();
      if (r > o_.ignore_beyond || r < 1e-6) continue;
      f -= weight * (p / r) / std::max(r, o_.min_radius);
    }
  };
  add(laser, o_.laser_weight);
  add(sonar, o_.sonar_weight);
  return f;
}

Command Avoidance::steer(const Vec2& goal, const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar) const {
  Vec2 dir = push(laser, sonar);
  if (goal.norm() > 1e-6) dir += goal_pull() * goal.normalized();
  Command c;
  if (dir.norm() < 1e-9) return c;
  const double error = std::atan2(dir.y(), dir.x());
  c.w = std::clamp(o_.turn_gain * error, -o_.max_turn_rate, o_.max_turn_rate);
  // Clearance ahead: the nearest return in the front half.
  double clearance = 1e9;
  for (const auto& p : in_the_way(laser, sonar))
    if (p.x() > 0 && std::abs(p.y()) < 0.6) clearance = std::min(clearance, p.x());
  const double slow = std::clamp((clearance - o_.min_clearance) / (o_.slow_radius - o_.min_clearance), 0.0, 1.0);
  c.v = o_.max_speed * std::max(0.0, std::cos(error)) * slow;
  // Nothing to gain by creeping at the goal.
  if (goal.norm() < 0.3) c.v = std::min(c.v, goal.norm());
  return c;
}

Command Avoidance::turn(double rate, const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar) const {
  const Command spin{0.0, std::clamp(rate, -o_.max_turn_rate, o_.max_turn_rate)};
  // The nearest return inside the sweep, and whether the way away from it
  // (ahead or behind) has one inside the sweep too.
  const std::vector<Vec2> near = in_the_way(laser, sonar);
  const Vec2* nearest = nullptr;
  for (const auto& p : near)
    if (p.norm() < o_.sweep_radius && (!nearest || p.norm() < nearest->norm())) nearest = &p;
  if (!nearest || std::abs(nearest->x()) < 1e-6) return spin;
  const double away = nearest->x() > 0 ? -1.0 : 1.0;
  for (const auto& p : near)
    if (p.norm() < o_.sweep_radius && p.x() * away > 0) return spin;
  return {away * std::min(o_.edge_speed, o_.max_speed), 0.0};
}

std::vector<Vec2> Avoidance::in_the_way(const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar) const {
  std::vector<Vec2> out = laser;
  const Eigen::Rotation2Dd left(o_.sonar_half_cone), right(-o_.sonar_half_cone);
  for (const auto& p : sonar) {
    out.push_back(p);
    if (o_.sonar_half_cone > 0) {
      out.push_back(left * p);
      out.push_back(right * p);
    }
  }
  return out;
}

}  // namespace wallslam::explore
