#pragma once
// What is around the robot, all the way round: 360 one-degree bins of
// obstacle points in the robot frame. The latest laser scan fills the bins
// it covers (the front 181); points seen earlier are carried by the robot's
// motion and keep the bins behind it, until the scan sees those bins again
// or they fall out of `max_range` (paper §VI). One memory per sensor.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "wallslam/geometry/pose2.hpp"

namespace wallslam::explore {

using Vec2 = Eigen::Vector2d;

class ObstacleMemory {
 public:
  static constexpr int kBins = 360;
  explicit ObstacleMemory(double max_range = 40.0) : max_range_(max_range) {}

  // The robot moved by `delta` (in its previous frame): carry the points.
  void move(const geometry::Pose2& delta);
  // A new reading covering bearings [from, to] (rad, robot frame): those
  // bins are replaced by `points` (robot frame; none = free).
  void replace(double from, double to, const std::vector<Vec2>& points);
  void clear_bin_range(double from, double to);
  // A reading from a sensor at `apex` (robot frame) looking along
  // `direction` over +-`half_angle` that saw nothing nearer than `range`,
  // and its `echo` if any, which is put. Within `near` of the robot's
  // centre only what lies inside that cone as the sensor sees it, and
  // nearer than `range`, is gone: an obstacle beside a sonar on the body's
  // corner, out of its cone though on a bearing from the centre the cone
  // spans, is still there. Further out, the bins of the cone's bearings
  // from the centre are cleared, as `replace` does.
  void replace_cone(const Vec2& apex, double direction, double half_angle, double range,
                    const std::optional<Vec2>& echo, double near);

  // Every remembered point (robot frame).
  std::vector<Vec2> points() const;

 private:
  static int bin_of(double bearing);
  // Calls `f` with the index of every bin over bearings [from, to].
  template <class F>
  static void for_each_bin(double from, double to, F&& f);
  void put(const Vec2& p);
  std::array<std::optional<Vec2>, kBins> bins_{};  // the nearest return in each bin
  double max_range_;
};

}  // namespace wallslam::explore
