#include "explore_node.hpp"

#include <cmath>

#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/tilt.hpp"

namespace wallslam::explore {

namespace msgs = core::msgs;
using core::PluginSpec;

void ExploreNode::add_common_interface(PluginSpec& s) {
  s.param("region", std::vector<double>{-1e6, -1e6, 1e6, 1e6}, "m", "Rectangle to explore: xmin ymin xmax ymax")
      .size(4);
  s.param("return_home", true, "", "Drive back to the start when done (or out of budget)");
  s.param("max_time", 0.0, "s", "Budget: exploring time (0: none)").min(0);
  s.param("max_distance", 0.0, "m", "Budget: distance driven (0: none)").min(0);
  s.param("max_home_time", 900.0, "s", "Giving up on the way home after this long (stops, status stuck)").min(1);
  s.param("shell_radius", 0.9, "m", "Distance from a wall at which its push balances the pull to the goal").min(0.2);
  s.param("laser_weight", 5.0, "", "Weight of a laser return against a sonar return").min(0);
  s.param("sonar_weight", 1.0, "", "Weight of a sonar return").min(0);
  s.param("max_speed", 0.8, "m/s", "Top speed (within the robot's limit)").min(0.05);
  s.param("turn_rate", 0.6, "rad/s", "Rate of the full turns at decision points").min(0.05);
  s.param("fat_width", 3.0, "m", "Width of a fat scan (free corridor)").min(0.5);
  s.param("min_choice", 5.0, "m", "Shortest fat scan that is a choice").min(0.5);
  s.param("region_margin", 2.0, "m", "Edges stay this far inside the region").min(0);
  s.param("goal_radius", 1.5, "m", "A goal this close is reached").min(0.2);
  s.param("home_radius", 1.0, "m", "Home this close is reached").min(0.2);
  s.param("grid_resolution", 0.5, "m", "Cell size of the occupancy grid of what the laser saw").range(0.1, 5);
  s.param("free_range", 10.0, "m", "Beams clear grid cells at most this far (about the range at which walls get mapped)").min(1);
  s.param("inflation", 0.6, "m", "Paths through the grid keep this far from occupied cells").min(0);
  s.param("ground_clearance", 0.15, "m",
          "Laser returns lower than this above the ground under the robot (by pitch and roll) are the ground").min(-1);
  s.subscribes_port<msgs::pose_t>("pose", "The SLAM pose (map frame), once per scan");
  s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans (obstacles and fat scans)");
  s.subscribes_port<msgs::sonar_ring_t>("sonar", "Sonar rings (obstacles below the laser)", false);
  s.publishes_port<msgs::cmd_vel_t>("cmd_vel", "Velocity commands for the base", true);
  s.publishes_port<msgs::explorer_state_t>("state", "What the explorer is doing (goal, decision points, status)");
}

namespace {

// The grid covers the region (and a little around it, for walls on its
// edge), but never more than a kilometre square.
Region grid_area(const core::Params& p) {
  const auto& r = p.get_doubles("region");
  const double pad = 5, limit = 500;
  return {std::max(r[0] - pad, -limit), std::max(r[1] - pad, -limit), std::min(r[2] + pad, limit),
          std::min(r[3] + pad, limit)};
}

GridOptions grid_options(const core::Params& p) {
  GridOptions g;
  g.resolution = p.get_double("grid_resolution");
  g.free_range = p.get_double("free_range");
  return g;
}

FrontierOptions inflation_options(const core::Params& p) {
  FrontierOptions f;
  f.inflation = p.get_double("inflation");
  return f;
}

}  // namespace

ExploreNode::ExploreNode(core::NodeContext& ctx)
    : ctx_(ctx),
      cmd_pub_(ctx.publisher<msgs::cmd_vel_t>("cmd_vel")),
      state_pub_(ctx.publisher<msgs::explorer_state_t>("state")),
      laser_(ctx.robot().laser.range_max),
      sonar_(ctx.robot().sonar.range_max),
      grid_(grid_area(ctx.params()), grid_options(ctx.params())),
      planner_options_(inflation_options(ctx.params())),
      planner_(planner_options_) {
  const core::Params& p = ctx.params();
  const auto& r = p.get_doubles("region");
  region_ = {r[0], r[1], r[2], r[3]};
  if (!(region_.xmax > region_.xmin && region_.ymax > region_.ymin))
    throw std::invalid_argument("node '" + ctx.name() + "': region must be xmin ymin xmax ymax with min < max");
  return_home_ = p.get_bool("return_home");
  max_time_ = p.get_double("max_time");
  max_distance_ = p.get_double("max_distance");
  max_home_time_ = p.get_double("max_home_time");
  AvoidanceOptions a;
  a.shell_radius = p.get_double("shell_radius");
  a.laser_weight = p.get_double("laser_weight");
  a.sonar_weight = p.get_double("sonar_weight");
  a.max_speed = std::min(p.get_double("max_speed"), ctx.robot().base.max_speed);
  a.max_turn_rate = ctx.robot().base.max_turn_rate;
  a.sweep_radius = 0.5 * std::hypot(ctx.robot().base.length, ctx.robot().base.width) + 0.1;
  a.min_clearance = 0.5 * ctx.robot().base.length + 0.1;
  a.sonar_half_cone = 0.5 * ctx.robot().sonar.cone;
  a.beam_spacing = ctx.robot().laser.beams > 1 ? ctx.robot().laser.fov / (ctx.robot().laser.beams - 1) : 0.0174533;
  avoidance_ = Avoidance(a);
  turn_rate_ = std::min(p.get_double("turn_rate"), a.max_turn_rate);
  fat_width_ = p.get_double("fat_width");
  max_fat_length_ = ctx.robot().laser.range_max;
  choice_options_.min_length = p.get_double("min_choice");
  choice_options_.region_margin = p.get_double("region_margin");
  goal_radius_ = p.get_double("goal_radius");
  home_radius_ = p.get_double("home_radius");
  ground_clearance_ = p.get_double("ground_clearance");
  ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& m) { on_scan(m); });
  ctx.subscribe<msgs::sonar_ring_t>("sonar", [this](const msgs::sonar_ring_t& m) { on_sonar(m); });
  ctx.subscribe<msgs::pose_t>("pose", [this](const msgs::pose_t& m) { on_pose(m); });
}

void ExploreNode::on_scan(const msgs::laser_scan_t& m) {
  scans_[m.utime] = m;
  while (scans_.size() > 20) scans_.erase(scans_.begin());
}

void ExploreNode::on_sonar(const msgs::sonar_ring_t& m) {
  insert_sonar(m);
  // Each sonar's cone, as seen from the robot's centre, now holds its echo
  // or nothing: echoes are replaced, not piled up.
  for (int i = 0; i < m.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double r = m.ranges[k];
    const bool echo = std::isfinite(r) && r > 0 && r < m.range_max;
    const Pose2 mount{m.sensor_x[k], m.sensor_y[k], m.sensor_yaw[k]};
    const Vec2 tip = mount.transform({echo ? r : static_cast<double>(m.range_max), 0.0});
    const double bearing = std::atan2(tip.y(), tip.x()), half = 0.5 * m.cone_angle;
    sonar_.replace(bearing - half, bearing + half, echo ? std::vector<Vec2>{tip} : std::vector<Vec2>{});
  }
}

void ExploreNode::insert_sonar(const msgs::sonar_ring_t& m) {
  // Echoes mark the grid where they come from (at the latest pose): what
  // only the sonar sees, below the laser, is then planned around too.
  if (!last_pose_) return;
  std::vector<Beam> echoes;
  for (int i = 0; i < m.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double r = m.ranges[k];
    if (!std::isfinite(r) || r <= 0 || r >= m.range_max) continue;
    const Pose2 mount{m.sensor_x[k], m.sensor_y[k], m.sensor_yaw[k]};
    const Vec2 at = last_pose_->transform(mount.transform({r, 0.0}));
    echoes.push_back({at, at, true});
  }
  grid_.insert(echoes);
}

std::vector<Vec2> ExploreNode::obstacles() const {
  std::vector<Vec2> all = laser_.points();
  const auto s = sonar_.points();
  all.insert(all.end(), s.begin(), s.end());
  return all;
}

std::vector<double> ExploreNode::fat_scans_around() const {
  return fat_scans(obstacles(), fat_width_, max_fat_length_, fat_step_);
}

void ExploreNode::start_turn(const Pose2& pose) {
  turned_ = 0;
  last_heading_ = pose.theta;
}

bool ExploreNode::full_turn_done(const Pose2& pose) {
  turned_ += geometry::angle_diff(pose.theta, last_heading_);
  last_heading_ = pose.theta;
  return std::abs(turned_) >= 2 * M_PI;
}

bool ExploreNode::stalled(double seconds, double distance) const {
  // Watched for long enough, and never further than `distance` from here
  // over the last `seconds`.
  if (progress_.empty() || (now_ - progress_.front().first) * 1e-6 < seconds) return false;
  const Vec2& here = progress_.back().second;
  for (const auto& [t, p] : progress_)
    if ((now_ - t) * 1e-6 <= seconds && (p - here).norm() >= distance) return false;
  return true;
}

std::optional<Vec2> ExploreNode::detour(const Pose2& pose, const Vec2& goal) const {
  // Corridors just wide enough for the robot: the robot that is stuck is
  // close to a wall, and 3 m wide ones would all start at that wall.
  const double width = ctx_.robot().base.width + 0.7;
  const auto fat = fat_scans(obstacles(), width, max_fat_length_, fat_step_);
  const Vec2 to_goal = goal - pose.position();
  const double goal_bearing = std::atan2(to_goal.y(), to_goal.x());
  constexpr double kMinFree = 4.0, kMaxLeg = 8.0, kKeepOff = 2.0;
  double best_score = 0;
  std::optional<Vec2> best;
  for (std::size_t k = 0; k < fat.size(); ++k) {
    if (fat[k] < kMinFree) continue;
    const double bearing = pose.theta - M_PI + static_cast<double>(k) * fat_step_;
    const double toward = std::cos(geometry::angle_diff(bearing, goal_bearing));
    if (toward < -0.2) continue;  // not backwards
    const double leg = std::min(fat[k] - kKeepOff, kMaxLeg);
    const double score = leg * (1.2 + toward);
    if (score > best_score) {
      best_score = score;
      best = pose.position() + leg * Vec2(std::cos(bearing), std::sin(bearing));
    }
  }
  return best;
}

bool ExploreNode::budget_spent() const {
  if (max_time_ > 0 && start_utime_ >= 0 && (now_ - start_utime_) * 1e-6 >= max_time_) return true;
  return max_distance_ > 0 && path_length_ >= max_distance_;
}

std::vector<Vec2> ExploreNode::way_home(const Pose2&) const {
  // The decision trail backwards, loops cut: from each point the route goes
  // on from the earliest visit to that place, since the robot drove from
  // there to here once already.
  constexpr double kSamePlace = 5.0;  // m
  std::vector<Vec2> route;
  for (int i = static_cast<int>(decision_trail_.size()) - 1; i >= 0;) {
    const Vec2& here = decision_trail_[static_cast<std::size_t>(i)];
    route.push_back(here);
    int first = i;
    for (int k = 0; k < i; ++k)
      if ((decision_trail_[static_cast<std::size_t>(k)] - here).norm() < kSamePlace) {
        first = k;
        break;
      }
    i = first - 1;
  }
  return route;
}

void ExploreNode::insert_scan(const Pose2& pose, const msgs::pose_t& m, const msgs::laser_scan_t& s) {
  const Pose2 mount{s.sensor_pose[0], s.sensor_pose[1], s.sensor_pose[3]};
  // Returns at the height of the ground under the robot (gravity frame)
  // are the tilted laser plane meeting the terrain, not obstacles.
  // The laser's own height above the ground, tilted with the robot.
  const double laser_height = s.sensor_pose[2] * std::cos(m.pitch) * std::cos(m.roll);
  std::vector<Vec2> pts;
  std::vector<Beam> beams;
  const Vec2 laser_world = pose.transform(mount.position());
  int ground = 0;
  for (int i = 0; i < s.nranges; ++i) {
    const double r = s.ranges[static_cast<std::size_t>(i)];
    if (std::isnan(r) || r <= s.range_min) continue;
    const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
    const bool returned = std::isfinite(r) && r < s.range_max;
    const double reach = returned ? r : static_cast<double>(s.range_max);
    const Vec2 p = mount.transform({reach * std::cos(a), reach * std::sin(a)});
    const bool is_ground =
        returned && laser_height + geometry::plane_height(p.x(), p.y(), m.pitch, m.roll) < ground_clearance_;
    ground += is_ground;
    beams.push_back({laser_world, pose.transform(p), returned && !is_ground});
    if (returned && !is_ground) pts.push_back(p);
  }
  grid_.insert(beams);
  ground_returns_ += ground;
  const double a0 = s.angle_min + mount.theta, a1 = a0 + (s.nranges - 1) * static_cast<double>(s.angle_increment);
  laser_.replace(a0, a1, pts);
}

void ExploreNode::on_pose(const msgs::pose_t& m) {
  const Pose2 pose{m.x, m.y, m.theta};
  now_ = m.utime;
  if (start_utime_ < 0) {
    start_utime_ = m.utime;
    home_ = pose.position();
  }
  // Carry the memories by the motion since the last pose, then this scan.
  if (last_pose_) {
    const Pose2 delta = pose.relative_to(*last_pose_);
    laser_.move(delta);
    sonar_.move(delta);
    path_length_ += (pose.position() - last_pose_->position()).norm();
  }
  last_pose_ = pose;
  grid_.mark_driven(pose.position());
  if (auto it = scans_.find(m.utime); it != scans_.end()) {
    insert_scan(pose, m, it->second);
    scans_.erase(scans_.begin(), std::next(it));
  }
  progress_.emplace_back(m.utime, pose.position());
  while (progress_.size() > 2 && (m.utime - progress_.front().first) * 1e-6 > 60) progress_.pop_front();

  if (done_) {
    act(pose, Action::stop());
    publish_state(m.utime);
    return;
  }
  if (m.status == msgs::pose_t::STATUS_LOST) {
    // Stop where we are: a lost pose cannot be trusted to drive anywhere.
    done_ = true;
    status_ = "lost";
    set_mode("done");
    ctx_.metrics().fault("lost", "the SLAM pose was reported lost; stopped");
    act(pose, Action::stop());
    publish_state(m.utime);
    return;
  }
  if (!going_home_) {
    const bool spent = budget_spent();
    Action a = spent ? Action::finished() : explore(pose);
    if (a.kind == Action::Finished) {
      status_ = spent ? "budget" : "explored";
      if (return_home_) {
        start_home(pose);
      } else {
        done_ = true;
        set_mode("done");
        a = Action::stop();
      }
    }
    if (!going_home_) {
      act(pose, a);
      publish_state(m.utime);
      return;
    }
  }
  act(pose, go_home(pose));
  publish_state(m.utime);
}

void ExploreNode::start_home(const Pose2& pose) {
  going_home_ = true;
  home_since_ = now_;
  home_planned_ = -1;
  set_mode("return_home");
  forget_progress();
  plan_home(pose);
}

std::vector<Vec2> ExploreNode::waypoints(const std::vector<Vec2>& path, double spacing) {
  std::vector<Vec2> out;
  for (const auto& p : path)
    if (out.empty() || (p - out.back()).norm() >= spacing) out.push_back(p);
  if (!path.empty() && (out.back() - path.back()).norm() > 1e-9) out.push_back(path.back());
  return out;
}

void ExploreNode::plan_home(const Pose2& pose) {
  // Through the grid's free space; where it knows no way, the strategy's.
  home_planned_ = now_;
  planner_.plan(grid_, pose.position(), /*through_driven=*/true);
  auto path = planner_.path_to(grid_, grid_.cell(home_));
  if (!path.empty()) {
    home_route_ = waypoints(path, 3.0);
    home_route_.push_back(home_);
    return;
  }
  if (!home_route_.empty()) return;
  ctx_.metrics().count("home_without_grid_path");
  home_route_ = way_home(pose);
  home_route_.push_back(home_);
}

void ExploreNode::shortcut(const Pose2& pose, std::vector<Vec2>& route) const {
  // The furthest waypoint in plain sight (the grid shows a clear straight
  // way there) is the next one: routes made of decision points zig-zag.
  constexpr double kSight = 30.0;  // m: further lines are not trusted
  for (std::size_t k = route.size(); k-- > 1;) {
    if ((route[k] - pose.position()).norm() > kSight) continue;
    if (grid_.line_clear(pose.position(), route[k], planner_options_.inflation)) {
      route.erase(route.begin(), route.begin() + static_cast<std::ptrdiff_t>(k));
      return;
    }
  }
}

Action ExploreNode::go_home(const Pose2& pose) {
  const double to_home = (home_ - pose.position()).norm();
  const bool out_of_time = (now_ - home_since_) * 1e-6 > max_home_time_;
  if (to_home < home_radius_ || out_of_time || stalled(90, 0.5)) {
    if (to_home >= home_radius_) {
      ctx_.metrics().fault("stuck", "could not get home; stopped");
      status_ = "stuck";
    }
    done_ = true;
    set_mode("done");
    return Action::stop();
  }
  // Held off the way (the avoidance's local minimum): a detour, for a while.
  if (detour_) {
    if ((*detour_ - pose.position()).norm() > goal_radius_ && (now_ - detour_since_) * 1e-6 < 20)
      return Action::drive(*detour_);
    detour_.reset();
    home_planned_ = -1;
  }
  if (home_planned_ < 0 || (now_ - home_planned_) * 1e-6 >= 5.0) plan_home(pose);
  while (home_route_.size() > 1 && (home_route_.front() - pose.position()).norm() < goal_radius_)
    home_route_.erase(home_route_.begin());
  shortcut(pose, home_route_);
  if (stalled(20, 1.0)) {
    detour_ = detour(pose, home_route_.front());
    detour_since_ = now_;
    forget_progress();
    if (detour_) {
      ctx_.metrics().count("detours");
      return Action::drive(*detour_);
    }
  }
  return Action::drive(home_route_.front());
}

void ExploreNode::act(const Pose2& pose, const Action& a) {
  current_ = a;
  Command c;
  if (a.kind == Action::Drive) c = avoidance_.steer(pose.inverse_transform(a.goal), laser_.points(), sonar_.points());
  if (a.kind == Action::Turn) c = avoidance_.turn(a.turn_rate, laser_.points(), sonar_.points());
  // Pinned against something (driving, yet not moving for a while): back
  // off straight for a moment, then the avoidance has room again.
  if (a.kind == Action::Drive && now_ >= backing_until_ && stalled(8, 0.2) && now_ - backed_at_ > 30'000'000) {
    backing_until_ = now_ + 2'500'000;
    backed_at_ = now_;
    ctx_.metrics().count("backed_off");
  }
  if (now_ < backing_until_) c = {-0.2, 0.0};
  msgs::cmd_vel_t out{};
  out.utime = now_;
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
  s.decision_state = decision_state();
  for (const auto& d : decision_points()) {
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
  m.set("duration_s", start_utime_ >= 0 ? (now_ - start_utime_) * 1e-6 : 0.0);
  m.count("commands", commands_);
  m.count("ground_returns", ground_returns_);
  m.count("decision_points", static_cast<int64_t>(decision_points().size()));
  m.count("finished", done_ ? 1 : 0);
}

}  // namespace wallslam::explore
