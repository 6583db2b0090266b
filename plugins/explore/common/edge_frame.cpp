#include "edge_frame.hpp"

#include <algorithm>
#include <cmath>

namespace wallslam::explore {

EdgeFrame::EdgeFrame(const Vec2& origin, const Vec2& end) : origin_(origin), end_(end) {
  length_ = (end - origin).norm();
  u_ = length_ > 1e-9 ? Vec2((end - origin) / length_) : Vec2::UnitY();
}

Vec2 EdgeFrame::to_edge(const Vec2& world) const {
  const Vec2 d = world - origin_;
  const Vec2 right(u_.y(), -u_.x());  // y along u, x to its right
  return {right.dot(d), u_.dot(d)};
}

Vec2 EdgeFrame::to_world(const Vec2& edge) const {
  const Vec2 right(u_.y(), -u_.x());
  return origin_ + edge.x() * right + edge.y() * u_;
}

double EdgeFrame::heading() const { return std::atan2(u_.y(), u_.x()); }

bool GapWatcher::update(const std::vector<Vec2>& points, double robot_y, Side* side) {
  // The occupied stretches of each side along the edge, within the window.
  const double lo = robot_y - o_.behind, hi = robot_y + o_.ahead;
  std::vector<double> ys[2];
  for (const auto& p : points) {
    if (p.y() < lo || p.y() > hi) continue;
    const double x = p.x();
    if (x > 0.3 && x <= o_.side_range) ys[kRight].push_back(p.y());
    if (x < -0.3 && x >= -o_.side_range) ys[kLeft].push_back(p.y());
  }
  for (int s = 0; s < 2; ++s) {
    auto& v = ys[s];
    std::sort(v.begin(), v.end());
    // Longest opening in the window, counting its ends.
    double longest = 0, last = lo;
    for (double y : v) {
      longest = std::max(longest, y - last);
      last = y;
    }
    longest = std::max(longest, hi - last);
    if (longest < o_.gap_length * 0.5) {
      blocked_[s] = true;  // a wall runs along this side
    } else if (blocked_[s] && longest >= o_.gap_length) {
      blocked_[s] = false;
      *side = static_cast<Side>(s);
      return true;
    }
  }
  return false;
}

}  // namespace wallslam::explore
