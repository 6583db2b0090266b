#include "motion_control.hpp"

#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::explore {

MotionControl::MotionControl(const MotionOptions& o, const Surroundings& surroundings)
    : o_(o), surroundings_(surroundings), avoidance_(o.avoidance) {}

void MotionControl::observe(int64_t utime, const Vec2& position) {
  now_ = utime;
  progress_.emplace_back(utime, position);
  while (progress_.size() > 2 && (utime - progress_.front().first) * 1e-6 > 60) progress_.pop_front();
}

Command MotionControl::command(const Pose2& pose, const Action& a, bool& backed_off) {
  Command c;
  const auto& laser = surroundings_.laser();
  const auto& sonar = surroundings_.sonar();
  if (a.kind == Action::Drive) c = avoidance_.steer(pose.inverse_transform(a.goal), laser.points(), sonar.points());
  if (a.kind == Action::Turn) c = avoidance_.turn(a.turn_rate, laser.points(), sonar.points());
  // Pinned against something (driving, yet not moving for a while): back
  // off straight for a moment, then the avoidance has room again.
  backed_off = false;
  if (a.kind == Action::Drive && now_ >= backing_until_ && stalled(8, 0.2) && now_ - backed_at_ > 30'000'000) {
    backing_until_ = now_ + 2'500'000;
    backed_at_ = now_;
    backed_off = true;
  }
  if (now_ < backing_until_) c = {-0.2, 0.0};
  return c;
}

void MotionControl::start_turn(const Pose2& pose) {
  turned_ = 0;
  last_heading_ = pose.theta;
}

bool MotionControl::full_turn_done(const Pose2& pose) {
  turned_ += geometry::angle_diff(pose.theta, last_heading_);
  last_heading_ = pose.theta;
  return std::abs(turned_) >= 2 * M_PI;
}

bool MotionControl::stalled(double seconds, double distance) const {
  // Watched for long enough, and never further than `distance` from here
  // over the last `seconds`.
  if (progress_.empty() || (now_ - progress_.front().first) * 1e-6 < seconds) return false;
  const Vec2& here = progress_.back().second;
  for (const auto& [t, p] : progress_)
    if ((now_ - t) * 1e-6 <= seconds && (p - here).norm() >= distance) return false;
  return true;
}

std::optional<Vec2> MotionControl::detour(const Pose2& pose, const Vec2& goal) const {
  // Corridors just wide enough for the robot: the robot that is stuck is
  // close to a wall, and 3 m wide ones would all start at that wall.
  const auto fat = surroundings_.fat_scans_around(o_.detour_width);
  const double step = surroundings_.fat_step();
  const Vec2 to_goal = goal - pose.position();
  const double goal_bearing = std::atan2(to_goal.y(), to_goal.x());
  constexpr double kMinFree = 4.0, kMaxLeg = 8.0, kKeepOff = 2.0;
  double best_score = 0;
  std::optional<Vec2> best;
  for (std::size_t k = 0; k < fat.size(); ++k) {
    if (fat[k] < kMinFree) continue;
    const double bearing = pose.theta - M_PI + static_cast<double>(k) * step;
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

}  // namespace wallslam::explore
