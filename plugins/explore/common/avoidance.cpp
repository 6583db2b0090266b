#include "avoidance.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

namespace wallslam::explore {

template <class F>
void Avoidance::for_each_in_the_way(const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar, F&& f) const {
  for (const auto& p : laser) f(p);
  const Eigen::Rotation2Dd left(o_.sonar_half_cone), right(-o_.sonar_half_cone);
  for (const auto& p : sonar) {
    f(p);
    if (o_.sonar_half_cone > 0) {
      f(left * p);
      f(right * p);
    }
  }
}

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
  for_each_in_the_way(laser, sonar, [&](const Vec2& p) {
    if (p.x() > 0 && std::abs(p.y()) < 0.6) clearance = std::min(clearance, p.x());
  });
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
  std::optional<Vec2> nearest;
  for_each_in_the_way(laser, sonar, [&](const Vec2& p) {
    if (p.norm() < o_.sweep_radius && (!nearest || p.norm() < nearest->norm())) nearest = p;
  });
  if (!nearest || std::abs(nearest->x()) < 1e-6) return spin;
  const double away = nearest->x() > 0 ? -1.0 : 1.0;
  bool boxed = false;
  for_each_in_the_way(laser, sonar, [&](const Vec2& p) { boxed = boxed || (p.norm() < o_.sweep_radius && p.x() * away > 0); });
  if (boxed) return spin;
  return {away * std::min(o_.edge_speed, o_.max_speed), 0.0};
}

}  // namespace wallslam::explore
