#include "edge_travel.hpp"

#include <cmath>

#include "fat_scan.hpp"

namespace wallslam::explore {

void EdgeTravel::add_params(core::PluginSpec& s) {
  s.param("gap_length", 4.0, "m", "Opening beside the robot that stops it for a decision").range(0.5, 100);
  s.param("side_range", 6.0, "m", "Returns this far to a side count for that side's blockage").range(0.5, 100);
}

GapOptions EdgeTravel::gap_options(const core::Params& p) {
  GapOptions g;
  g.gap_length = p.get_double("gap_length");
  g.side_range = p.get_double("side_range");
  return g;
}

EdgeTravel::Step EdgeTravel::step(const Pose2& pose) {
  std::vector<Vec2> obstacles_world;
  for (const auto& p : parts_.surroundings.obstacles()) obstacles_world.push_back(pose.transform(p));
  Step out;
  if (phase_ == Phase::Travel && should_stop(pose, obstacles_world)) {
    phase_ = Phase::Decide;
    turning_ = false;
  }
  if (phase_ == Phase::Start || phase_ == Phase::Decide) {
    if (!turning_) {
      if (phase_ == Phase::Start) start_heading_ = pose.theta;
      parts_.motion.start_turn(pose);
      turning_ = true;
      parts_.set_mode(phase_ == Phase::Start ? "start" : "decide");
    }
    if (!parts_.motion.full_turn_done(pose)) {
      out.action = Action::turn(parts_.motion.turn_rate());
      return out;
    }
    turning_ = false;
    out.deciding = true;
    parts_.home.record_decision(pose.position());
    out.choices = make_choices(parts_.surroundings.fat_scans_around(), parts_.surroundings.fat_step(), pose.position(), pose.theta, reference(),
                               parts_.region, parts_.choices);
    out.action = Action::stop();
    phase_ = Phase::Chosen;
    return out;
  }
  if (phase_ == Phase::Travel) {
    out.action = Action::drive(edge_->end());
    return out;
  }
  out.action = Action::stop();  // waiting for take()
  return out;
}

void EdgeTravel::take(const Pose2& pose, const Choice& c) {
  edge_ = EdgeFrame(pose.position(), c.end);
  gaps_.reset();
  phase_ = Phase::Travel;
  parts_.set_mode("travel");
  parts_.motion.forget_progress();
}

bool EdgeTravel::should_stop(const Pose2& pose, const std::vector<Vec2>& obstacles_world) {
  const Vec2 here = pose.position();
  const Vec2 on_edge = edge_->to_edge(here);
  if ((edge_->end() - here).norm() < parts_.goal_radius) return true;
  if (on_edge.y() >= edge_->length() - parts_.goal_radius) return true;
  if (parts_.motion.stalled(15, 1.0)) return true;
  std::vector<Vec2> edge_points;
  edge_points.reserve(obstacles_world.size());
  for (const auto& p : obstacles_world) edge_points.push_back(edge_->to_edge(p));
  GapWatcher::Side side;
  // A gap counts once the robot is properly on its way (not the one it
  // turned out of).
  if (gaps_.update(edge_points, on_edge.y(), &side) && on_edge.y() > 4.0) return true;
  // Blocked straight ahead.
  const Pose2 facing{here.x(), here.y(), edge_->heading()};
  std::vector<Vec2> local;
  for (const auto& p : obstacles_world) local.push_back(facing.inverse_transform(p));
  return fat_scan(local, 0.0, 1.2, 10.0) < 1.2;
}

}  // namespace wallslam::explore
