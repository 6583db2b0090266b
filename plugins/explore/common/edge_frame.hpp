#pragma once
// The edge the robot travels (paper §VI, Fig. 3): a line from where it
// decided (origin) towards a chosen endpoint. In the edge frame y runs along
// the edge and x > 0 is to its right, so that every scan splits into right
// and left, and the robot's progress is its y.
//
// GapWatcher follows each side: once a side has been blocked (a wall or
// fence along the path) and then shows a continuous opening at least
// `gap_length` long beside the robot, it reports a gap there (the end of
// the wall on the right at point C of Fig. 3), which stops the robot for a
// decision.

#include <Eigen/Core>
#include <vector>

#include "wallslam/geometry/pose2.hpp"

namespace wallslam::explore {

using Vec2 = Eigen::Vector2d;

class EdgeFrame {
 public:
  EdgeFrame() = default;
  EdgeFrame(const Vec2& origin, const Vec2& end);
  // A map-frame point in the edge frame (x right, y along).
  Vec2 to_edge(const Vec2& world) const;
  Vec2 to_world(const Vec2& edge) const;
  double length() const { return length_; }
  const Vec2& origin() const { return origin_; }
  const Vec2& end() const { return end_; }
  double heading() const;  // map-frame direction of the edge

 private:
  Vec2 origin_ = Vec2::Zero(), end_ = Vec2::UnitY(), u_ = Vec2::UnitY();
  double length_ = 1;
};

struct GapOptions {
  double side_range = 6.0;   // m: points this far to a side (edge x) count for that side
  double gap_length = 4.0;   // m of continuous opening beside the robot
  double behind = 3.0;       // m: the window reaches this far behind the robot along the edge...
  double ahead = 3.0;        // ...and this far ahead
};

class GapWatcher {
 public:
  enum Side { kRight = 0, kLeft = 1 };
  explicit GapWatcher(GapOptions o = {}) : o_(o) {}
  void reset() { blocked_[0] = blocked_[1] = false; }
  // A scan's points in the edge frame and the robot's progress y; returns
  // true and the side when a gap opens.
  bool update(const std::vector<Vec2>& edge_points, double robot_y, Side* side);
  bool blocked(Side s) const { return blocked_[s]; }

 private:
  GapOptions o_;
  bool blocked_[2] = {false, false};
};

}  // namespace wallslam::explore
