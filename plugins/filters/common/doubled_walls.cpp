#include "doubled_walls.hpp"

#include <algorithm>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

namespace {

bool doubled(const WallSegment2& longer, const WallSegment2& shorter, const DoubledWallOptions& o) {
  const Eigen::Vector2d d = longer.second - longer.first;
  const double length = d.norm();
  const Eigen::Vector2d e = shorter.second - shorter.first;
  if (length < 1e-9 || e.norm() < 1e-9) return false;
  const Eigen::Vector2d u = d / length, n(-u.y(), u.x());
  const double sine = std::abs(u.x() * e.y() - u.y() * e.x()) / e.norm();
  if (sine > std::sin(geometry::deg2rad(o.max_angle_deg))) return false;
  for (const Eigen::Vector2d& p : {shorter.first, shorter.second})
    if (std::abs(n.dot(p - longer.first)) > o.max_distance) return false;
  const double a = u.dot(shorter.first - longer.first), b = u.dot(shorter.second - longer.first);
  const double overlap = std::min(length, std::max(a, b)) - std::max(0.0, std::min(a, b));
  return overlap >= o.min_overlap;
}

}  // namespace

int count_doubled_walls(const std::vector<WallSegment2>& walls, const DoubledWallOptions& options) {
  int pairs = 0;
  for (std::size_t i = 0; i < walls.size(); ++i)
    for (std::size_t j = i + 1; j < walls.size(); ++j) {
      const bool i_longer = (walls[i].second - walls[i].first).squaredNorm() >=
                            (walls[j].second - walls[j].first).squaredNorm();
      if (doubled(i_longer ? walls[i] : walls[j], i_longer ? walls[j] : walls[i], options)) ++pairs;
    }
  return pairs;
}

}  // namespace wallslam::filters
