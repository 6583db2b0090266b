#pragma once
// What a choice could still show. Among the occupancy grid's cells in the
// region along the choice's corridor (3 m wide, from the node to where the
// choice ends) and within `radius` of that end:
// - ground not looked at yet (OccupancyGrid::seen, within the grid's seen
//   range) that open ground looked at leads into: the inside of a building
//   whose walls were seen all round is never looked at, and leads nowhere;
// - obstacles seen only from beyond the grid's free range, whose walls
//   would not be mapped from there.
// A choice with little of either leads where the laser has looked, and has
// been near enough to whatever stands there.

#include <cstdint>
#include <vector>

#include "choices.hpp"
#include "occupancy_grid.hpp"

namespace wallslam::explore {

// Per grid cell (OccupancyGrid::index): 1 where the cell is not looked at
// and joined, through cells not looked at, to open ground that was.
std::vector<uint8_t> open_unknown(const OccupancyGrid& grid);

struct ChoiceView {
  int cells = 0;          // in the region
  int unknown = 0;        // of them, open unknown (open_unknown)
  int far_obstacles = 0;  // of them, obstacles seen only from afar (OccupancyGrid::seen_only_from_afar)
};

ChoiceView choice_view(const OccupancyGrid& grid, const std::vector<uint8_t>& open_unknown, const Region& region,
                       const Vec2& from, const Choice& choice, double radius);

}  // namespace wallslam::explore
