#pragma once
// Travelling an edge and deciding at its end, shared by the paper's
// explorer and the graph explorer: start with a full turn and take the
// longest fat scan; drive the edge watching both sides for gaps; stop at the
// end, at a gap, when blocked or stalled; turn a full circle there and list
// the choices. What to choose is the strategy's.

#include <optional>
#include <vector>

#include "choices.hpp"
#include "edge_frame.hpp"
#include "strategy.hpp"

namespace wallslam::explore {

class EdgeTravel {
 public:
  enum class Phase { Start, Travel, Decide, Chosen };
  explicit EdgeTravel(ExplorerParts& parts, GapOptions gaps = {}) : parts_(parts), gaps_(gaps) {}
  // The gap-watching parameters of the strategies that travel edges.
  static void add_params(core::PluginSpec& spec);
  static GapOptions gap_options(const core::Params& params);

  // Runs one step. When a decision point has been turned around, returns
  // Decide with `choices` filled (the strategy then calls take()).
  struct Step {
    Action action;
    bool deciding = false;           // a full turn just finished here
    std::vector<Choice> choices;     // then: the options
  };
  Step step(const Pose2& pose);
  // Sets off along a choice from here.
  void take(const Pose2& pose, const Choice& c);
  // The heading of the edge just driven ("forward" at a decision).
  double reference() const { return edge_ ? edge_->heading() : start_heading_; }
  const std::optional<EdgeFrame>& edge() const { return edge_; }

 private:
  bool should_stop(const Pose2& pose, const std::vector<Vec2>& obstacles_world);
  ExplorerParts& parts_;
  GapWatcher gaps_;
  Phase phase_ = Phase::Start;
  bool turning_ = false;
  std::optional<EdgeFrame> edge_;
  double start_heading_ = 0;
};

}  // namespace wallslam::explore
