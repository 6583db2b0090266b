// frontier: frontier-based exploration on an occupancy grid, the common
// modern baseline (see README.md).

#include <cmath>
#include <optional>

#include "explore_node.hpp"
#include "frontiers.hpp"
#include "occupancy_grid.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::explore {

class FrontierExplorer : public Strategy {
 public:
  static core::PluginSpec spec() {
    core::PluginSpec s("frontier", core::PluginKind::Explore,
                       "Frontier exploration: an occupancy grid from the scans, frontiers between known-free and "
                       "unknown space, the nearest (or best-gain) one first; then drives home");
    ExploreNode::add_common_interface(s);
    s.param("min_frontier", 8, "cells", "Smaller frontiers are ignored").range(1, 1e6);
    s.choice("selection", "nearest", {"nearest", "gain"},
             "nearest: the closest frontier; gain: the largest per metre of travel");
    s.param("replan_period", 2.0, "s", "How often the frontiers are searched again while driving").range(0.2, 3600);
    s.param("lookahead", 3.0, "m", "The point this far along the path is the avoidance's goal").range(0.5, 100);
    return s;
  }

  explicit FrontierExplorer(ExplorerParts& parts)
      : parts_(parts), search_(frontier_options(parts.context.params(), parts.planner)) {
    const auto& p = parts.context.params();
    gain_ = p.get_string("selection") == "gain";
    replan_period_ = p.get_double("replan_period");
    lookahead_ = p.get_double("lookahead");
  }

 private:
  static FrontierOptions frontier_options(const core::Params& p, FrontierOptions f) {
    f.min_cells = static_cast<int>(p.get_int("min_frontier"));
    return f;
  }

  Action explore(const Pose2& pose) override {
    // A full turn first, so that the grid knows all round.
    if (!started_) {
      if (!turning_) {
        parts_.motion.start_turn(pose);
        turning_ = true;
        parts_.set_mode("start");
      }
      if (!parts_.motion.full_turn_done(pose)) return Action::turn(parts_.motion.turn_rate());
      started_ = true;
    }
    if (goal_ && parts_.motion.stalled(20, 1.0)) {
      failed_.push_back(*goal_);
      parts_.context.metrics().count("unreachable_frontiers");
      goal_.reset();
      parts_.motion.forget_progress();
    }
    const bool reached = goal_ && (*goal_ - pose.position()).norm() < parts_.goal_radius;
    if (!goal_ || reached || (parts_.motion.now() - planned_at_) * 1e-6 >= replan_period_) {
      if (!plan(pose)) return Action::finished();
    }
    return Action::drive(lookahead_point(pose));
  }

  // Picks the frontier to go to; false when none is left.
  bool plan(const Pose2& pose) {
    planned_at_ = parts_.motion.now();
    // The cells driven over are a way out whatever the beams said of them
    // since: returns grazed in a cluttered corner close the cells behind the
    // robot, and with no way left to any frontier it called the site
    // explored (lab, seeds 1, 3 and 8: at 41 % coverage after 200 s).
    const auto frontiers = search_.search(grid(), pose.position(), parts_.region, true);
    const Frontier* best = nullptr;
    double best_score = -1;
    for (const auto& f : frontiers) {
      if (given_up(f.goal_xy)) continue;
      const double score = gain_ ? f.cells.size() * grid().resolution() / (f.distance + 5.0) : 1.0 / (1.0 + f.distance);
      if (score > best_score) {
        best_score = score;
        best = &f;
      }
    }
    if (!best) {
      goal_.reset();
      return false;
    }
    if (!goal_ || (*goal_ - best->goal_xy).norm() > 2 * grid().resolution()) {
      points_.push_back({best->goal_xy, static_cast<int>(frontiers.size()), 0});
      parts_.home.record_decision(pose.position());
      if (goal_) parts_.motion.forget_progress();
    }
    goal_ = best->goal_xy;
    path_ = search_.path_to(grid(), best->goal);
    parts_.set_mode("to_frontier");
    return true;
  }

  bool given_up(const Vec2& p) const {
    for (const auto& f : failed_)
      if ((f - p).norm() < 3.0) return true;
    return false;
  }

  // The first path point at least `lookahead` away (or the goal).
  Vec2 lookahead_point(const Pose2& pose) const {
    for (const auto& p : path_)
      if ((p - pose.position()).norm() >= lookahead_) return p;
    return goal_ ? *goal_ : pose.position();
  }

  std::vector<DecisionPoint> decision_points() const override { return points_; }

  const OccupancyGrid& grid() const { return parts_.surroundings.grid(); }

  ExplorerParts& parts_;
  FrontierSearch search_;
  bool gain_ = false, started_ = false, turning_ = false;
  double replan_period_ = 2, lookahead_ = 3;
  std::optional<Vec2> goal_;
  std::vector<Vec2> path_, failed_;
  int64_t planned_at_ = 0;
  std::vector<DecisionPoint> points_;
};

}  // namespace wallslam::explore

WALLSLAM_PLUGIN(wallslam::explore::StrategyPlugin<wallslam::explore::FrontierExplorer>)
