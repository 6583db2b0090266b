#pragma once
// Frontier search on an occupancy grid (the common modern baseline for
// exploration): frontier cells are free cells next to unknown ones, grouped
// 8-connected into frontiers; a Dijkstra search from the robot through
// free cells kept clear of obstacles by `inflation` gives each frontier its
// distance and a path to it.

#include <Eigen/Core>
#include <vector>

#include "occupancy_grid.hpp"

namespace wallslam::explore {

struct FrontierOptions {
  double inflation = 0.6;  // m: cells this close to an occupied cell are not driven through
  int min_cells = 6;       // frontiers smaller than this are noise
  double goal_clearance = 1.2;  // m: a frontier's goal is at least this far from occupied cells
};

struct Frontier {
  std::vector<Eigen::Vector2i> cells;
  Eigen::Vector2i goal = Eigen::Vector2i::Zero();  // its cell nearest to the robot
  double distance = 0;                             // m through free space to `goal`
  Vec2 goal_xy = Vec2::Zero();
};

class FrontierSearch {
 public:
  explicit FrontierSearch(FrontierOptions o = {}) : o_(o) {}
  // Distances from `robot` through free space; then the frontiers inside
  // `region` that can be reached, nearest first.
  // With `through_driven`, as plan().
  std::vector<Frontier> search(const OccupancyGrid& grid, const Vec2& robot, const Region& region,
                               bool through_driven = false);
  // Only the distances from `robot` (for path_to); with `through_driven`,
  // the cells the robot drove over are passable whatever the beams said of
  // them since (the way back to where it came from).
  void plan(const OccupancyGrid& grid, const Vec2& robot, bool through_driven = false) {
    dijkstra(grid, grid.cell(robot), through_driven);
  }
  // After search(): the way to a cell (map-frame points, robot first), or
  // empty if it cannot be reached.
  std::vector<Vec2> path_to(const OccupancyGrid& grid, const Eigen::Vector2i& goal) const;
  double distance_to(const OccupancyGrid& grid, const Eigen::Vector2i& goal) const;

 private:
  void dijkstra(const OccupancyGrid& grid, const Eigen::Vector2i& start, bool through_driven = false);
  // Cells within `radius` of an occupied cell.
  std::vector<bool> blocked(const OccupancyGrid& grid, double radius) const;
  FrontierOptions o_;
  std::vector<float> dist_;
  std::vector<int> previous_;
};

}  // namespace wallslam::explore
