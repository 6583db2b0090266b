// state_machine: the paper's reactive explorer (see README.md).

#include "decision_machine.hpp"
#include "edge_travel.hpp"
#include "explore_node.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::explore {

class StateMachineExplorer : public Strategy {
 public:
  static core::PluginSpec spec() {
    core::PluginSpec s("state_machine", core::PluginKind::Explore,
                       "The paper's explorer: fat scans, edges with gap watching, full turns at decision points and "
                       "a 9-state stochastic decision machine favouring circuits of buildings");
    ExploreNode::add_common_interface(s);
    EdgeTravel::add_params(s);
    return s;
  }

  explicit StateMachineExplorer(ExplorerParts& parts)
      : parts_(parts),
        travel_(parts, EdgeTravel::gap_options(parts.context.params())),
        machine_(parts.context.seed()) {}

 private:
  Action explore(const Pose2& pose) override {
    EdgeTravel::Step s = travel_.step(pose);
    if (!s.deciding) return s.action;
    points_.push_back({pose.position(), static_cast<int>(s.choices.size()), 0});
    std::vector<Turn> available;
    for (const auto& c : s.choices) available.push_back(c.turn);
    const int t = machine_.decide(available);
    if (t < 0) {
      parts_.context.metrics().count("dead_ends");
      return Action::finished();  // nowhere to go
    }
    for (const auto& c : s.choices)
      if (static_cast<int>(c.turn) == t) {
        travel_.take(pose, c);
        parts_.context.metrics().count(std::string("turns.") + to_string(c.turn));
        break;
      }
    return Action::drive(travel_.edge()->end());
  }

  int decision_state() const override { return machine_.state(); }
  std::vector<DecisionPoint> decision_points() const override { return points_; }

  ExplorerParts& parts_;
  EdgeTravel travel_;
  DecisionMachine machine_;
  std::vector<DecisionPoint> points_;
};

}  // namespace wallslam::explore

WALLSLAM_PLUGIN(wallslam::explore::StrategyPlugin<wallslam::explore::StateMachineExplorer>)
