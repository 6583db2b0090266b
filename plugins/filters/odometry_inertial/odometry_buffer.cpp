#include "odometry_buffer.hpp"

#include <algorithm>
#include <cmath>

namespace wallslam::filters {

bool OdometryBuffer::add(int64_t utime, const geometry::Pose2& pose) {
  if (!readings_.empty() && utime <= readings_.back().utime) return false;
  OdometryReading r{utime, pose, 0.0};
  if (!readings_.empty()) {
    const OdometryReading& prev = readings_.back();
    const geometry::Pose2 step = pose.relative_to(prev.pose);
    const double d = std::hypot(step.x, step.y);
    r.path = prev.path + (step.x >= 0 ? d : -d);
  }
  readings_.push_back(r);
  return true;
}

std::deque<OdometryReading>::const_iterator OdometryBuffer::first_not_before(int64_t utime) const {
  return std::lower_bound(readings_.begin(), readings_.end(), utime,
                          [](const OdometryReading& r, int64_t t) { return r.utime < t; });
}

std::optional<OdometryReading> OdometryBuffer::at(int64_t utime) const {
  if (readings_.empty() || utime < readings_.front().utime || utime > readings_.back().utime) return std::nullopt;
  const auto hi = first_not_before(utime);
  if (hi->utime == utime) return *hi;
  const auto lo = hi - 1;
  const double u = double(utime - lo->utime) / double(hi->utime - lo->utime);
  OdometryReading r;
  r.utime = utime;
  r.pose.x = lo->pose.x + u * (hi->pose.x - lo->pose.x);
  r.pose.y = lo->pose.y + u * (hi->pose.y - lo->pose.y);
  r.pose.theta = geometry::wrap_angle(lo->pose.theta + u * geometry::angle_diff(hi->pose.theta, lo->pose.theta));
  r.path = lo->path + u * (hi->path - lo->path);
  return r;
}

double OdometryBuffer::largest_gap(int64_t t0, int64_t t1) const {
  double gap = 0;
  for (std::size_t i = 1; i < readings_.size(); ++i) {
    // Pairs that overlap (t0, t1): one that starts at t1 is the next
    // interval's gap, one that ends at t0 the previous one's.
    if (readings_[i].utime <= t0 || readings_[i - 1].utime >= t1) continue;
    gap = std::max(gap, (readings_[i].utime - readings_[i - 1].utime) * 1e-6);
  }
  return gap;
}

OdometryBuffer::SquaredSteps OdometryBuffer::squared_steps(int64_t t0, int64_t t1) const {
  SquaredSteps sum;
  for (std::size_t i = 1; i < readings_.size(); ++i) {
    const OdometryReading &lo = readings_[i - 1], &hi = readings_[i];
    const int64_t from = std::max(t0, lo.utime), to = std::min(t1, hi.utime);
    if (to <= from) continue;
    const double share = double(to - from) / double(hi.utime - lo.utime);
    const double distance = share * (hi.path - lo.path);
    const double turn = share * geometry::angle_diff(hi.pose.theta, lo.pose.theta);
    sum.distance2 += distance * distance;
    sum.turn2 += turn * turn;
  }
  return sum;
}

std::optional<OdometryBuffer::GapPosition> OdometryBuffer::inside_gap(int64_t utime, double min_gap_s) const {
  if (readings_.empty() || utime <= readings_.front().utime || utime >= readings_.back().utime) return std::nullopt;
  const auto hi = first_not_before(utime);
  const auto lo = hi - 1;
  if (hi->utime == utime || (hi->utime - lo->utime) * 1e-6 <= min_gap_s) return std::nullopt;
  GapPosition g;
  g.fraction = double(utime - lo->utime) / double(hi->utime - lo->utime);
  g.distance = std::abs(hi->path - lo->path);
  g.turn = std::abs(geometry::angle_diff(hi->pose.theta, lo->pose.theta));
  return g;
}

void OdometryBuffer::prune_before(int64_t utime) {
  while (readings_.size() > 2 && readings_[1].utime < utime) readings_.pop_front();
}

}  // namespace wallslam::filters
