#pragma once
// Map walls binned by where they are, so that the walls near the robot are
// found without looking at every wall of a large map.

#include <Eigen/Core>
#include <unordered_map>
#include <vector>

namespace wallslam::filters {

class WallGrid {
 public:
  explicit WallGrid(double cell = 10.0) : cell_(cell) {}
  // (Re)places a wall by its endpoints; a wall is listed in every cell its
  // bounding box touches.
  void place(int wall, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  void remove(int wall);
  // Walls whose cells meet the disc (sorted, without repeats).
  std::vector<int> near(const Eigen::Vector2d& center, double radius) const;

 private:
  using Key = long long;
  Key key(int cx, int cy) const { return (static_cast<Key>(cx) << 32) ^ static_cast<Key>(static_cast<unsigned>(cy)); }
  double cell_;
  std::unordered_map<Key, std::vector<int>> cells_;
  std::unordered_map<int, std::vector<Key>> where_;
};

}  // namespace wallslam::filters
