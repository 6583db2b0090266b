#pragma once
// Reactive obstacle avoidance (paper §VI): every remembered laser and sonar
// return pushes the robot away along the line from it, with a magnitude
// 1/r per point (an object's points grow like 1/r as it nears, so its push
// grows like 1/r^2); laser returns weigh `laser_weight` times sonar ones.
// A constant pull towards the goal balances the push of a wall at
// `shell_radius`, so the robot keeps about that far from things while it
// heads for the goal. The sum gives the heading to steer; the speed drops
// as the heading error grows and as obstacles get close.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace wallslam::explore {

using Vec2 = Eigen::Vector2d;

struct AvoidanceOptions {
  double shell_radius = 0.9;    // m
  double laser_weight = 5.0;
  double sonar_weight = 1.0;
  double beam_spacing = 0.0174533;  // rad between laser returns (sets the pull that balances a wall)
  double ignore_beyond = 8.0;   // m: returns further away do not push
  double min_radius = 0.2;      // m: closer returns count as this close
  double max_speed = 0.8;       // m/s
  double max_turn_rate = 0.8;   // rad/s
  double turn_gain = 1.5;       // rad/s per rad of heading error
  double slow_radius = 1.5;     // m: below this clearance the speed falls linearly to 0 at min_clearance
  double min_clearance = 0.55;  // m from the robot's centre: stop going forward
  double body_half_length = 0.525;  // m: the footprint about the turning axis, for the sweep
  double body_half_width = 0.40;    // m
  double sweep_margin = 0.08;       // m kept between the turning body and what it passes
  double turn_lookahead = 0.35;     // rad of the turn checked ahead (about half a second of it)
  double edge_speed = 0.15;     // m/s: moving out of the way before turning on the spot
  double sonar_half_cone = 0;   // rad: an echo lies somewhere on its cone's arc, this far either side
};

struct Command {
  double v = 0, w = 0;
};

class Avoidance {
 public:
  explicit Avoidance(AvoidanceOptions o = {}) : o_(o) {}
  // The pull that balances a long straight wall at the shell radius.
  double goal_pull() const;
  // Push of the returns (robot frame), each vector pointing away from them.
  Vec2 push(const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar) const;
  // Steering towards `goal` (robot frame) among the returns; where that
  // is nearly a turn on the spot, with the turn's care for the corners.
  Command steer(const Vec2& goal, const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar) const;
  // Turning on the spot by `rate` (sign: direction), within the limits,
  // where the body's corners, turned through the next `turn_lookahead`,
  // keep `sweep_margin` from every return (the robot drives up to
  // `min_clearance` of things, and its corners reach further). Where they
  // would not: straight ahead or back a little, whichever way the body is
  // clear (away from the nearest return first); else the other way round,
  // if that sweep is clear; else nothing, until something changes.
  Command turn(double rate, const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar) const;

 private:
  // Calls `f` with every return that can be in the way: the laser's, and
  // each sonar echo at its bearing and at both edges of its cone (the sonar
  // says how far, not where across the cone).
  template <class F>
  void for_each_in_the_way(const std::vector<Vec2>& laser, const std::vector<Vec2>& sonar, F&& f) const;
  // What to do instead of turning on the spot at `w` (sign: direction)
  // where that would sweep the body's corners into something (see
  // `turn`); nothing where the turn is clear.
  std::optional<Command> make_room_to_turn(double w, const std::vector<Vec2>& laser,
                                           const std::vector<Vec2>& sonar) const;
  // Whether `p` (robot frame) lies within the body, turned by `angle` and
  // grown by `margin`.
  bool in_body(const Vec2& p, double angle, double margin) const;
  // Whether the body, turned through `angle` (sign: direction), comes
  // within the margin of one of `points` (near ones only) it is clear of
  // now; points within the margin already must stay off the bare body.
  bool turn_touches(double angle, const std::vector<Vec2>& points) const;
  // Whether the body, moved straight by `step` (m, sign: direction), holds
  // one of `points`.
  bool move_touches(double step, const std::vector<Vec2>& points) const;
  AvoidanceOptions o_;
};

}  // namespace wallslam::explore
