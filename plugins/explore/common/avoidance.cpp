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
  // Barely moving, it turns on the spot (a goal behind, a wall ahead): its
  // corners sweep as in a turn (mock town, frontier, seed 1: the building
  // corner beside the rear one, three times).
  if (c.v < o_.edge_speed && c.w != 0)
    if (const auto room = make_room_to_turn(c.w, laser, sonar)) return *room;
  return c;
}

bool Avoidance::in_body(const Vec2& p, double angle, double margin) const {
  const Vec2 q = Eigen::Rotation2Dd(-angle) * p;
  return std::abs(q.x()) <= o_.body_half_length + margin && std::abs(q.y()) <= o_.body_half_width + margin;
}

bool Avoidance::turn_touches(double angle, const std::vector<Vec2>& points) const {
  constexpr double kStep = 0.035;  // rad: a corner moves under 3 cm per step
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(angle) / kStep)));
  for (const Vec2& p : points) {
    const double margin = in_body(p, 0, o_.sweep_margin) ? 0.0 : o_.sweep_margin;
    for (int k = 1; k <= steps; ++k)
      if (in_body(p, angle * k / steps, margin)) return true;
  }
  return false;
}

bool Avoidance::move_touches(double step, const std::vector<Vec2>& points) const {
  for (const Vec2& p : points)
    if (in_body(p - Vec2(step, 0), 0, 0.5 * o_.sweep_margin)) return true;
  return false;
}

std::optional<Command> Avoidance::make_room_to_turn(double w, const std::vector<Vec2>& laser,
                                                    const std::vector<Vec2>& sonar) const {
  // Only returns the turning body can reach matter.
  std::vector<Vec2> near;
  const double reach = std::hypot(o_.body_half_length, o_.body_half_width) + o_.sweep_margin;
  for_each_in_the_way(laser, sonar, [&](const Vec2& p) {
    if (p.norm() < reach) near.push_back(p);
  });
  const double ahead = w >= 0 ? o_.turn_lookahead : -o_.turn_lookahead;
  if (near.empty() || !turn_touches(ahead, near)) return std::nullopt;
  // Along the heading: away from the nearest return first.
  const Vec2 nearest = *std::min_element(near.begin(), near.end(), [](const Vec2& a, const Vec2& b) {
    return a.norm() < b.norm();
  });
  const double away = nearest.x() > 0 ? -1.0 : 1.0;
  const double speed = std::min(o_.edge_speed, o_.max_speed);
  for (const double dir : {away, -away})
    if (!move_touches(dir * 0.1, near)) return Command{dir * speed, 0.0};
  if (!turn_touches(-ahead, near)) return Command{0.0, -w};
  return Command{};
}

Command Avoidance::turn(double rate, const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar) const {
  const Command spin{0.0, std::clamp(rate, -o_.max_turn_rate, o_.max_turn_rate)};
  if (const auto room = make_room_to_turn(spin.w, laser, sonar)) return *room;
  return spin;
}

}  // namespace wallslam::explore
