#pragma once
// The drive home once exploring is over: a route through the occupancy
// grid's free space (cells the robot drove over count as free, whatever
// the laser says of them since), re-planned every few seconds and cut
// short to the furthest waypoint in plain sight; where the grid knows no
// way, the strategy's route or the decision trail backwards. Gives up
// after `max_time`, or when the robot no longer gets anywhere.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "frontiers.hpp"
#include "motion_control.hpp"
#include "surroundings.hpp"
#include "wallslam/metrics.hpp"

namespace wallslam::explore {

struct WayHomeOptions {
  double home_radius = 1;    // m: home this close is reached
  double goal_radius = 1.5;  // m: a waypoint this close is reached
  double max_time = 900;     // s: then the robot gives up (stuck)
  FrontierOptions planner;   // the grid planner (inflation)
};

class WayHome {
 public:
  // A strategy's own way home (map-frame waypoints), when it has one.
  using StrategyRoute = std::function<std::optional<std::vector<Vec2>>(const Pose2&)>;

  WayHome(const WayHomeOptions& o, const Surroundings& surroundings, MotionControl& motion,
          core::NodeMetrics& metrics);

  void set_home(const Vec2& home) { home_ = home; }
  // Where a decision was made (the trail the default route retraces).
  void record_decision(const Vec2& at) { decision_trail_.push_back(at); }

  struct Step {
    Action action;
    bool done = false;   // home, or given up
    bool stuck = false;  // given up away from home
  };
  void start(const Pose2& pose, const StrategyRoute& strategy_route);
  Step step(const Pose2& pose, const StrategyRoute& strategy_route);

  // Points every `spacing` m along a grid path (its last point kept).
  static std::vector<Vec2> waypoints(const std::vector<Vec2>& path, double spacing);

 private:
  void plan(const Pose2& pose, const StrategyRoute& strategy_route);
  std::vector<Vec2> decision_trail_backwards() const;
  // Drops the waypoints before the furthest one in plain sight.
  void shortcut(const Pose2& pose);

  WayHomeOptions o_;
  const Surroundings& surroundings_;
  MotionControl& motion_;
  core::NodeMetrics& metrics_;
  FrontierSearch planner_;
  Vec2 home_ = Vec2::Zero();
  std::vector<Vec2> route_;
  int64_t since_ = 0, planned_ = -1, detour_since_ = 0;
  std::optional<Vec2> detour_;
  std::vector<Vec2> decision_trail_;  // where decisions were made, in order
};

}  // namespace wallslam::explore
