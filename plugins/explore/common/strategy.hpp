#pragma once
// An exploration strategy, and what it may use of the explorer around it.
// The node (explore_node.hpp) owns the parts — surroundings, motion
// control, way home — and calls the strategy once per SLAM pose; the
// strategy answers with an Action (drive to a goal, turn, stop, finished).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "choices.hpp"
#include "motion_control.hpp"
#include "surroundings.hpp"
#include "way_home.hpp"
#include "wallslam/plugin.hpp"

namespace wallslam::explore {

struct DecisionPoint {
  Vec2 at = Vec2::Zero();
  int choices_total = 0, choices_open = 0;
};

// The explorer's parts a strategy works with.
struct ExplorerParts {
  core::NodeContext& context;       // parameters, seed, metrics
  const Region& region;             // what to explore (map frame)
  const ChoiceOptions& choices;     // which fat scans are choices
  const FrontierOptions& planner;   // the grid planner's settings
  double goal_radius;               // m: a goal this close is reached
  const Surroundings& surroundings;
  MotionControl& motion;
  WayHome& home;                    // record_decision()
  std::function<void(std::string)> set_mode;  // what the strategy is doing (explorer state)
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  // This scan's action; Finished when the region is explored.
  virtual Action explore(const Pose2& pose) = 0;
  virtual int decision_state() const { return -1; }
  virtual std::vector<DecisionPoint> decision_points() const { return {}; }
  // The strategy's own way home, for when the occupancy grid knows none
  // (nullopt: the decision trail backwards).
  virtual std::optional<std::vector<Vec2>> way_home(const Pose2& /*pose*/) const { return std::nullopt; }
};

}  // namespace wallslam::explore
