#pragma once
// What every explorer shares: the ports (SLAM pose, laser, sonar in;
// velocity commands and explorer state out), the obstacle memories and the
// avoidance that turns a goal into commands, the region, the budget (time,
// distance), stopping when the pose is lost, and the drive home.
//
// A strategy implements explore(): given the current pose, return what to
// do next (drive to a goal, turn on the spot, or finish). The node calls it
// once per SLAM pose, i.e. once per scan.

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "avoidance.hpp"
#include "choices.hpp"
#include "edge_frame.hpp"
#include "fat_scan.hpp"
#include "obstacle_memory.hpp"
#include "frontiers.hpp"
#include "occupancy_grid.hpp"
#include "wallslam/geometry/pose2.hpp"
#include "wallslam/plugin.hpp"

namespace wallslam::explore {

using geometry::Pose2;

// What a strategy wants this scan.
struct Action {
  enum Kind { Drive, Turn, Stop, Finished } kind = Stop;
  Vec2 goal = Vec2::Zero();  // Drive: map frame
  double turn_rate = 0;      // Turn: rad/s
  static Action drive(const Vec2& g) { return {Drive, g, 0}; }
  static Action turn(double rate) { return {Turn, Vec2::Zero(), rate}; }
  static Action stop() { return {Stop, Vec2::Zero(), 0}; }
  static Action finished() { return {Finished, Vec2::Zero(), 0}; }
};

struct DecisionPoint {
  Vec2 at = Vec2::Zero();
  int choices_total = 0, choices_open = 0;
};

class ExploreNode : public core::Node {
 public:
  // Ports and parameters common to every explorer, added to `spec`.
  static void add_common_interface(core::PluginSpec& spec);
  explicit ExploreNode(core::NodeContext& ctx);
  void finish() override;

 protected:
  // The strategy's step; `mode` names what it is doing (for the state).
  virtual Action explore(const Pose2& pose) = 0;
  virtual int decision_state() const { return -1; }
  virtual std::vector<DecisionPoint> decision_points() const { return {}; }
  // The way home when the occupancy grid knows none (the strategy may have
  // its own; default: retrace the decision points).
  virtual std::vector<Vec2> way_home(const Pose2& pose) const;

  // For strategies and their helpers (EdgeTravel).
 public:
  const Region& region() const { return region_; }
  std::vector<Vec2> obstacles() const;  // laser and sonar memories, robot frame
  std::vector<double> fat_scans_around() const;
  double fat_step() const { return fat_step_; }
  const ChoiceOptions& choice_options() const { return choice_options_; }
  double goal_radius() const { return goal_radius_; }
  void set_mode(std::string m) { mode_ = std::move(m); }
  // Turning: true once the robot has turned a full circle since start_turn().
  void start_turn(const Pose2& pose);
  bool full_turn_done(const Pose2& pose);
  double turn_rate() const { return turn_rate_; }
  core::NodeContext& context() { return ctx_; }
  int64_t now() const { return now_; }
  // Whether the robot made less than `distance` of progress over `seconds`.
  bool stalled(double seconds, double distance) const;
  void forget_progress() { progress_.clear(); }
  // Out of a local minimum of the avoidance (the goal straight behind a
  // wall): the end of the free corridor that best leads towards `goal`.
  std::optional<Vec2> detour(const Pose2& pose, const Vec2& goal) const;
  // Where a decision was made (the trail the default way home retraces).
  void record_decision(const Vec2& at) { decision_trail_.push_back(at); }
  // The occupancy grid of everything the laser has seen (map frame), and a
  // planner through its free space.
  const OccupancyGrid& grid() const { return grid_; }
  const FrontierOptions& planner_options() const { return planner_options_; }
  // Points every `spacing` m along a grid path (its last point kept).
  static std::vector<Vec2> waypoints(const std::vector<Vec2>& path, double spacing);
  // Drops the waypoints before the furthest one in plain sight.
  void shortcut(const Pose2& pose, std::vector<Vec2>& route) const;

 private:
  void on_scan(const core::msgs::laser_scan_t& m);
  void on_sonar(const core::msgs::sonar_ring_t& m);
  void insert_sonar(const core::msgs::sonar_ring_t& m);
  void on_pose(const core::msgs::pose_t& m);
  void act(const Pose2& pose, const Action& a);
  void insert_scan(const Pose2& pose, const core::msgs::pose_t& m, const core::msgs::laser_scan_t& s);
  void start_home(const Pose2& pose);
  Action go_home(const Pose2& pose);
  void plan_home(const Pose2& pose);
  void publish_state(int64_t utime);
  bool budget_spent() const;

  core::NodeContext& ctx_;
  core::Publisher<core::msgs::cmd_vel_t> cmd_pub_;
  core::Publisher<core::msgs::explorer_state_t> state_pub_;
  Avoidance avoidance_;
  ObstacleMemory laser_, sonar_;
  std::map<int64_t, core::msgs::laser_scan_t> scans_;  // waiting for their pose
  Region region_;
  OccupancyGrid grid_;
  FrontierOptions planner_options_;
  FrontierSearch planner_;
  ChoiceOptions choice_options_;
  double fat_width_ = 3, max_fat_length_ = 40, fat_step_ = 0.0174533, goal_radius_ = 1.5, home_radius_ = 1;
  double turn_rate_ = 0.6, max_time_ = 0, max_distance_ = 0, ground_clearance_ = 0.15;
  int64_t ground_returns_ = 0;
  bool return_home_ = true;
  std::optional<Pose2> last_pose_;
  Vec2 home_ = Vec2::Zero();
  double path_length_ = 0;
  int64_t start_utime_ = -1, now_ = 0;
  std::string mode_ = "start", status_ = "exploring";
  std::optional<Action> current_;
  // Returning home.
  std::vector<Vec2> home_route_;
  bool going_home_ = false, done_ = false;
  double max_home_time_ = 900;
  int64_t home_since_ = 0, home_planned_ = -1, detour_since_ = 0;
  int64_t backing_until_ = 0, backed_at_ = -1'000'000'000;
  std::optional<Vec2> detour_;
  // Turning.
  double turned_ = 0, last_heading_ = 0;
  // Progress watch: (time, position).
  std::deque<std::pair<int64_t, Vec2>> progress_;
  int64_t commands_ = 0;
  std::vector<Vec2> decision_trail_;  // where decisions were made, in order
};

}  // namespace wallslam::explore
