#include "explore_node.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wallslam::explore {

namespace msgs = core::msgs;
using core::PluginSpec;

void ExploreNode::add_common_interface(PluginSpec& s) {
  explore_params().declare(s);
  s.subscribes_port<msgs::pose_t>("pose", "The SLAM pose (map frame), once per scan");
  s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans (obstacles and fat scans)");
  s.subscribes_port<msgs::sonar_ring_t>("sonar", "Sonar rings (obstacles below the laser)", false);
  s.publishes_port<msgs::cmd_vel_t>("cmd_vel", "Velocity commands for the base", true);
  s.publishes_port<msgs::explorer_state_t>("state", "What the explorer is doing (goal, decision points, status)");
}

namespace {

Region region_of(const ExploreParams& p, const std::string& node) {
  const auto& r = p.region;
  const Region region{r[0], r[1], r[2], r[3]};
  if (!(region.xmax > region.xmin && region.ymax > region.ymin))
    throw std::invalid_argument("node '" + node + "': region must be xmin ymin xmax ymax with min < max");
  return region;
}

SurroundingsOptions surroundings_options(const ExploreParams& p, const core::Params& raw, const core::RobotModel& robot) {
  SurroundingsOptions s;
  // The grid covers the region (and a little around it, for walls on its
  // edge), but never more than a kilometre square.
  const auto& r = p.region;
  const double pad = 5, limit = 500;
  s.grid_area = {std::max(r[0] - pad, -limit), std::max(r[1] - pad, -limit), std::min(r[2] + pad, limit),
                 std::min(r[3] + pad, limit)};
  s.grid.resolution = p.grid_resolution;
  s.grid.free_range = p.free_range;
  // Only an explorer that asks for them (its own `seen_range` parameter)
  // has the grid note the cells its beams looked at: a pass along every
  // beam that the others would pay for nothing.
  s.grid.seen_range = raw.has("seen_range") ? raw.get_double("seen_range") : 0.0;
  s.laser_range = robot.laser.range_max;
  s.sonar_range = robot.sonar.range_max;
  s.body_reach = 0.5 * std::hypot(robot.base.length, robot.base.width) + 0.1;
  s.ground_clearance = p.ground_clearance;
  s.fat_width = p.fat_width;
  s.fat_length = robot.laser.range_max;
  return s;
}

MotionOptions motion_options(const ExploreParams& p, const core::RobotModel& robot) {
  MotionOptions m;
  AvoidanceOptions& a = m.avoidance;
  a.shell_radius = p.shell_radius;
  a.laser_weight = p.laser_weight;
  a.sonar_weight = p.sonar_weight;
  a.max_speed = std::min(p.max_speed, robot.base.max_speed);
  a.max_turn_rate = robot.base.max_turn_rate;
  a.body_half_length = 0.5 * robot.base.length;
  a.body_half_width = 0.5 * robot.base.width;
  a.min_clearance = 0.5 * robot.base.length + 0.1;
  a.sonar_half_cone = 0.5 * robot.sonar.cone;
  a.beam_spacing = robot.laser.beams > 1 ? robot.laser.fov / (robot.laser.beams - 1) : 0.0174533;
  m.turn_rate = std::min(p.turn_rate, a.max_turn_rate);
  m.detour_width = robot.base.width + 0.7;
  return m;
}

WayHomeOptions way_home_options(const ExploreParams& p, const FrontierOptions& planner) {
  WayHomeOptions h;
  h.home_radius = p.home_radius;
  h.goal_radius = p.goal_radius;
  h.max_time = p.max_home_time;
  h.planner = planner;
  return h;
}

ChoiceOptions choice_options(const ExploreParams& p) {
  ChoiceOptions c;
  c.min_length = p.min_choice;
  c.region_margin = p.region_margin;
  return c;
}

FrontierOptions planner_options(const ExploreParams& p) {
  FrontierOptions f;
  f.inflation = p.inflation;
  return f;
}

}  // namespace

ExploreNode::ExploreNode(core::NodeContext& ctx, const StrategyFactory& make_strategy)
    : ctx_(ctx),
      params_(explore_params().read(ctx.params())),
      cmd_pub_(ctx.publisher<msgs::cmd_vel_t>("cmd_vel")),
      state_pub_(ctx.publisher<msgs::explorer_state_t>("state")),
      region_(region_of(params_, ctx.name())),
      choice_options_(choice_options(params_)),
      planner_options_(planner_options(params_)),
      surroundings_(surroundings_options(params_, ctx.params(), ctx.robot())),
      motion_(motion_options(params_, ctx.robot()), surroundings_),
      home_(way_home_options(params_, planner_options_), surroundings_, motion_, ctx.metrics()),
      parts_{ctx,      region_, choice_options_, planner_options_, params_.goal_radius, surroundings_, motion_, home_,
             [this](std::string m) { mode_ = std::move(m); }},
      strategy_(make_strategy(parts_)) {
  ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& m) { surroundings_.hold_scan(m); });
  ctx.subscribe<msgs::sonar_ring_t>("sonar", [this](const msgs::sonar_ring_t& m) { surroundings_.insert_sonar(m); });
  ctx.subscribe<msgs::pose_t>("pose", [this](const msgs::pose_t& m) { on_pose(m); });
}

bool ExploreNode::budget_spent() const {
  const int64_t now = motion_.now();
  if (params_.max_time > 0 && start_utime_ >= 0 && (now - start_utime_) * 1e-6 >= params_.max_time) return true;
  return params_.max_distance > 0 && path_length_ >= params_.max_distance;
}

std::optional<double> ExploreNode::fraction_done() const {
  std::optional<double> f;
  if (params_.max_time > 0 && start_utime_ >= 0)
    f = (motion_.now() - start_utime_) * 1e-6 / params_.max_time;
  if (params_.max_distance > 0) f = std::max(f.value_or(0.0), path_length_ / params_.max_distance);
  if (done_) f = 1.0;
  if (f) f = std::min(1.0, *f);
  return f;
}

WayHome::StrategyRoute ExploreNode::strategy_route() const {
  return [this](const Pose2& pose) { return strategy_->way_home(pose); };
}

void ExploreNode::on_pose(const msgs::pose_t& m) {
  const Pose2 pose{m.x, m.y, m.theta};
  if (start_utime_ < 0) {
    start_utime_ = m.utime;
    home_.set_home(pose.position());
  }
  if (last_pose_) path_length_ += (pose.position() - last_pose_->position()).norm();
  last_pose_ = pose;
  surroundings_.observe_pose(pose, m);
  motion_.observe(m.utime, pose.position());

  if (!done_ && m.status == msgs::pose_t::STATUS_LOST) {
    // Stop where we are: a lost pose cannot be trusted to drive anywhere.
    ctx_.metrics().fault("lost", "the SLAM pose was reported lost; stopped");
    stop_here("lost");
  }
  if (done_) act(pose, Action::stop());
  else explore_or_go_home(pose);
  publish_state(m.utime);
}

void ExploreNode::stop_here(const std::string& status) {
  done_ = true;
  status_ = status;
  mode_ = "done";
}

void ExploreNode::explore_or_go_home(const Pose2& pose) {
  if (!going_home_) {
    const bool spent = budget_spent();
    Action a = spent ? Action::finished() : strategy_->explore(pose);
    if (a.kind == Action::Finished) {
      status_ = spent ? "budget" : "explored";
      if (params_.return_home) {
        going_home_ = true;
        mode_ = "return_home";
        home_.start(pose, strategy_route());
      } else {
        done_ = true;
        mode_ = "done";
        a = Action::stop();
      }
    }
    if (!going_home_) {
      act(pose, a);
      return;
    }
  }
  const WayHome::Step s = home_.step(pose, strategy_route());
  if (s.done) {
    if (s.stuck) {
      ctx_.metrics().fault("stuck", "could not get home; stopped");
      status_ = "stuck";
    }
    done_ = true;
    mode_ = "done";
  }
  act(pose, s.action);
}

void ExploreNode::act(const Pose2& pose, const Action& a) {
  current_ = a;
  bool backed_off = false;
  const Command c = motion_.command(pose, a, backed_off);
  if (backed_off) ctx_.metrics().count("backed_off");
  msgs::cmd_vel_t out{};
  out.utime = motion_.now();
  out.v = c.v;
  out.w = c.w;
  cmd_pub_.publish(out);
  ++commands_;
}

void ExploreNode::publish_state(int64_t utime) {
  msgs::explorer_state_t s{};
  s.utime = utime;
  s.strategy = ctx_.spec().name;
  s.mode = mode_;
  s.status = done_ ? status_ : going_home_ ? "returning" : "exploring";
  s.has_goal = current_ && current_->kind == Action::Drive;
  if (s.has_goal) {
    s.goal_x = current_->goal.x();
    s.goal_y = current_->goal.y();
  }
  s.region[0] = region_.xmin;
  s.region[1] = region_.ymin;
  s.region[2] = region_.xmax;
  s.region[3] = region_.ymax;
  s.path_length = path_length_;
  s.decision_state = strategy_->decision_state();
  for (const auto& d : strategy_->decision_points()) {
    msgs::decision_point_t p{};
    p.x = d.at.x();
    p.y = d.at.y();
    p.choices_total = d.choices_total;
    p.choices_open = d.choices_open;
    s.points.push_back(p);
  }
  s.npoints = static_cast<int32_t>(s.points.size());
  state_pub_.publish(s);
}

void ExploreNode::finish() {
  auto& m = ctx_.metrics();
  m.set("path_length_m", path_length_);
  m.set("duration_s", start_utime_ >= 0 ? (motion_.now() - start_utime_) * 1e-6 : 0.0);
  m.count("commands", commands_);
  m.count("ground_returns", surroundings_.ground_returns());
  m.count("decision_points", static_cast<int64_t>(strategy_->decision_points().size()));
  m.count("finished", done_ ? 1 : 0);
}

}  // namespace wallslam::explore
