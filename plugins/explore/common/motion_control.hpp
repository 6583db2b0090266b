#pragma once
// How the explorer moves: the avoidance that turns a goal (or a turn on
// the spot) into velocity commands, backing off when pinned, full turns,
// the progress watch that says when the robot has stalled, and detours out
// of the avoidance's local minima. Strategies and the way home ask for
// Actions; this makes them into commands.

#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

#include "avoidance.hpp"
#include "surroundings.hpp"
#include "wallslam/geometry/pose2.hpp"

namespace wallslam::explore {

// What a strategy (or the way home) wants this scan.
struct Action {
  enum Kind { Drive, Turn, Stop, Finished } kind = Stop;
  Vec2 goal = Vec2::Zero();  // Drive: map frame
  double turn_rate = 0;      // Turn: rad/s
  static Action drive(const Vec2& g) { return {Drive, g, 0}; }
  static Action turn(double rate) { return {Turn, Vec2::Zero(), rate}; }
  static Action stop() { return {Stop, Vec2::Zero(), 0}; }
  static Action finished() { return {Finished, Vec2::Zero(), 0}; }
};

struct MotionOptions {
  AvoidanceOptions avoidance;
  double turn_rate = 0.6;      // rad/s, full turns at decision points
  double detour_width = 1.4;   // m: corridors a detour takes (the robot's width and a margin)
};

class MotionControl {
 public:
  MotionControl(const MotionOptions& o, const Surroundings& surroundings);

  // The SLAM pose of this scan (the clock and the progress watch).
  void observe(int64_t utime, const Vec2& position);
  int64_t now() const { return now_; }

  // The command for an action; `backed_off` is counted when the robot,
  // driving yet pinned, backs off for a moment.
  Command command(const Pose2& pose, const Action& a, bool& backed_off);

  // Turning: true once the robot has turned a full circle since start_turn().
  void start_turn(const Pose2& pose);
  bool full_turn_done(const Pose2& pose);
  double turn_rate() const { return o_.turn_rate; }

  // Whether the robot made less than `distance` of progress over `seconds`.
  bool stalled(double seconds, double distance) const;
  void forget_progress() { progress_.clear(); }

  // Out of a local minimum of the avoidance (the goal straight behind a
  // wall): the end of the free corridor that best leads towards `goal`.
  std::optional<Vec2> detour(const Pose2& pose, const Vec2& goal) const;

 private:
  MotionOptions o_;
  const Surroundings& surroundings_;
  Avoidance avoidance_;
  int64_t now_ = 0;
  int64_t backing_until_ = 0, backed_at_ = -1'000'000'000;
  double turned_ = 0, last_heading_ = 0;
  std::deque<std::pair<int64_t, Vec2>> progress_;  // (time, position)
};

}  // namespace wallslam::explore
