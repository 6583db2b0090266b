#include "way_home.hpp"

namespace wallslam::explore {

WayHome::WayHome(const WayHomeOptions& o, const Surroundings& surroundings, MotionControl& motion,
                 core::NodeMetrics& metrics)
    : o_(o), surroundings_(surroundings), motion_(motion), metrics_(metrics), planner_(o.planner) {}

void WayHome::start(const Pose2& pose, const StrategyRoute& strategy_route) {
  since_ = motion_.now();
  planned_ = -1;
  motion_.forget_progress();
  plan(pose, strategy_route);
}

std::vector<Vec2> WayHome::waypoints(const std::vector<Vec2>& path, double spacing) {
  std::vector<Vec2> out;
  for (const auto& p : path)
    if (out.empty() || (p - out.back()).norm() >= spacing) out.push_back(p);
  if (!path.empty() && (out.back() - path.back()).norm() > 1e-9) out.push_back(path.back());
  return out;
}

void WayHome::plan(const Pose2& pose, const StrategyRoute& strategy_route) {
  // Through the grid's free space; where it knows no way, the strategy's.
  const OccupancyGrid& grid = surroundings_.grid();
  planned_ = motion_.now();
  planner_.plan(grid, pose.position(), /*through_driven=*/true);
  auto path = planner_.path_to(grid, grid.cell(home_));
  if (!path.empty()) {
    route_ = waypoints(path, 3.0);
    route_.push_back(home_);
    return;
  }
  if (!route_.empty()) return;
  metrics_.count("home_without_grid_path");
  const auto own = strategy_route ? strategy_route(pose) : std::nullopt;
  route_ = own ? *own : decision_trail_backwards();
  route_.push_back(home_);
}

std::vector<Vec2> WayHome::decision_trail_backwards() const {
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

void WayHome::shortcut(const Pose2& pose) {
  // The furthest waypoint in plain sight (the grid shows a clear straight
  // way there) is the next one: routes made of decision points zig-zag.
  constexpr double kSight = 30.0;  // m: further lines are not trusted
  for (std::size_t k = route_.size(); k-- > 1;) {
    if ((route_[k] - pose.position()).norm() > kSight) continue;
    if (surroundings_.grid().line_clear(pose.position(), route_[k], o_.planner.inflation)) {
      route_.erase(route_.begin(), route_.begin() + static_cast<std::ptrdiff_t>(k));
      return;
    }
  }
}

WayHome::Step WayHome::step(const Pose2& pose, const StrategyRoute& strategy_route) {
  const int64_t now = motion_.now();
  const double to_home = (home_ - pose.position()).norm();
  const bool out_of_time = (now - since_) * 1e-6 > o_.max_time;
  if (to_home < o_.home_radius || out_of_time || motion_.stalled(90, 0.5))
    return {Action::stop(), true, to_home >= o_.home_radius};
  // Held off the way (the avoidance's local minimum): a detour, for a while.
  if (detour_) {
    if ((*detour_ - pose.position()).norm() > o_.goal_radius && (now - detour_since_) * 1e-6 < 20)
      return {Action::drive(*detour_)};
    detour_.reset();
    planned_ = -1;
  }
  if (planned_ < 0 || (now - planned_) * 1e-6 >= 5.0) plan(pose, strategy_route);
  while (route_.size() > 1 && (route_.front() - pose.position()).norm() < o_.goal_radius) route_.erase(route_.begin());
  shortcut(pose);
  if (motion_.stalled(20, 1.0)) {
    detour_ = motion_.detour(pose, route_.front());
    detour_since_ = now;
    motion_.forget_progress();
    if (detour_) {
      metrics_.count("detours");
      return {Action::drive(*detour_)};
    }
  }
  return {Action::drive(route_.front())};
}

}  // namespace wallslam::explore
