#pragma once
// Routes (share/worlds/*_route.yaml): waypoints driven by a path-tracking
// controller, standing in for driving the robot by hand.

#include <filesystem>
#include <vector>

#include "wallslam/geometry/pose2.hpp"
#include "wallslam/robot.hpp"
#include "sim_world.hpp"

namespace wallslam::sim {

struct Route {
  std::filesystem::path file;
  std::vector<Vec2> waypoints;
  double speed = 0.8;         // m/s cruise
  double lookahead = 2.0;     // m
  double turn_in_place = 1.0; // rad: heading errors above this are turned on the spot
  double length() const;
};

// Throws InputError (file:line) for bad routes, or waypoints outside the world.
Route load_route(const std::filesystem::path& file, const World& world);

struct Command {
  double v = 0, w = 0;
};

// Pure pursuit along the route: the target is the point `lookahead` ahead of
// the closest point of the path; sharp heading errors are turned in place.
class RouteFollower {
 public:
  RouteFollower(Route route, const core::BaseModel& base);
  // The command at sim time t (s).
  Command command(const geometry::Pose2& pose, double t);
  bool done() const { return done_; }
  // No progress along the route for `stall_timeout` seconds: something blocks it.
  bool stalled() const { return stalled_; }
  double progress() const { return progress_; }  // arc length (m) driven along the route
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

 private:
  Vec2 point_at(double s) const;  // arc length -> point
  double project(const Vec2& p) const;  // closest arc length near the progress so far

  Route route_;
  core::BaseModel base_;
  std::vector<double> cumulative_;
  double progress_ = 0;
  bool done_ = false;
  bool turning_ = false;
  bool stalled_ = false;
  double best_progress_ = 0, best_progress_time_ = 0;
  static constexpr double kStallTimeout = 60.0;
};

}  // namespace wallslam::sim
