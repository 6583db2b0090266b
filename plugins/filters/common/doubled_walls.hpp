#pragma once
// Walls the map holds twice: two map walls on one line, overlapping. A map
// with such pairs has taken one wall for two (a loop not closed, a piece
// of a wall started as a wall of its own); the count is a check on the map
// that needs no ground truth.

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace wallslam::filters {

struct DoubledWallOptions {
  double max_angle_deg = 2.0;   // the two nearly parallel
  double max_distance = 0.15;   // m: the shorter's ends this close to the longer's line
  double min_overlap = 1.0;     // m: overlapping along it this far
};

using WallSegment2 = std::pair<Eigen::Vector2d, Eigen::Vector2d>;

// Pairs of segments that are one wall twice. Quadratic in the walls: for
// the end of a run, not for every scan.
int count_doubled_walls(const std::vector<WallSegment2>& walls, const DoubledWallOptions& options = {});

}  // namespace wallslam::filters
