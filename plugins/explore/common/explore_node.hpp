#pragma once
// The explorer node every strategy runs in: the ports (SLAM pose, laser,
// sonar in; velocity commands and explorer state out), the region, the
// budget (time, distance), stopping when the pose is lost, and handing
// over to the way home when the strategy is done. Its parts — the
// surroundings, the motion control, the way home — are composed here; the
// strategy is an object it holds, called once per SLAM pose.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "explore_parameters.hpp"
#include "strategy.hpp"
#include "wallslam/plugin.hpp"

namespace wallslam::explore {

class ExploreNode : public core::Node {
 public:
  using StrategyFactory = std::function<std::unique_ptr<Strategy>(ExplorerParts&)>;
  // Ports and parameters common to every explorer, added to `spec`.
  static void add_common_interface(core::PluginSpec& spec);
  ExploreNode(core::NodeContext& ctx, const StrategyFactory& make_strategy);
  void finish() override;
  // The part of the budget (time or distance, whichever is further) spent.
  std::optional<double> fraction_done() const override;

 private:
  void on_pose(const core::msgs::pose_t& m);
  void explore_or_go_home(const Pose2& pose);
  void stop_here(const std::string& status);
  void act(const Pose2& pose, const Action& a);
  void publish_state(int64_t utime);
  bool budget_spent() const;
  WayHome::StrategyRoute strategy_route() const;

  core::NodeContext& ctx_;
  ExploreParams params_;
  core::Publisher<core::msgs::cmd_vel_t> cmd_pub_;
  core::Publisher<core::msgs::explorer_state_t> state_pub_;
  Region region_;
  ChoiceOptions choice_options_;
  FrontierOptions planner_options_;
  Surroundings surroundings_;
  MotionControl motion_;
  WayHome home_;
  ExplorerParts parts_;
  std::unique_ptr<Strategy> strategy_;
  std::optional<Pose2> last_pose_;
  double path_length_ = 0;
  int64_t start_utime_ = -1;
  std::string mode_ = "start", status_ = "exploring";
  std::optional<Action> current_;
  bool going_home_ = false, done_ = false;
  int64_t commands_ = 0;
};

// The plugin class of one strategy S (S::spec(), S(ExplorerParts&)): the
// explorer node holding an S.
template <class S>
class StrategyPlugin : public ExploreNode {
 public:
  static core::PluginSpec spec() { return S::spec(); }
  explicit StrategyPlugin(core::NodeContext& ctx)
      : ExploreNode(ctx, [](ExplorerParts& parts) { return std::make_unique<S>(parts); }) {}
};

}  // namespace wallslam::explore
