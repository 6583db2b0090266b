#include "explore_parameters.hpp"

namespace wallslam::explore {

const core::ParamTable<ExploreParams>& explore_params() {
  using P = ExploreParams;
  static const auto table =
      core::ParamTable<P>()
          .add("region", &P::region, "m", "Rectangle to explore: xmin ymin xmax ymax")
          .size(4)
          .range(-1e7, 1e7)
          .add("return_home", &P::return_home, "", "Drive back to the start when done (or out of budget)")
          .add("max_time", &P::max_time, "s", "Budget: exploring time (0: none)")
          .range(0, 1e7)
          .add("max_distance", &P::max_distance, "m", "Budget: distance driven (0: none)")
          .range(0, 1e6)
          .add("max_home_time", &P::max_home_time, "s", "Giving up on the way home after this long (stops, status stuck)")
          .range(1, 1e6)
          .add("shell_radius", &P::shell_radius, "m", "Distance from a wall at which its push balances the pull to the goal")
          .range(0.2, 50)
          .add("laser_weight", &P::laser_weight, "", "Weight of a laser return against a sonar return")
          .range(0, 1000)
          .add("sonar_weight", &P::sonar_weight, "", "Weight of a sonar return")
          .range(0, 1000)
          .add("max_speed", &P::max_speed, "m/s", "Top speed (within the robot's limit)")
          .range(0.05, 10)
          .add("turn_rate", &P::turn_rate, "rad/s", "Rate of the full turns at decision points")
          .range(0.05, 10)
          .add("fat_width", &P::fat_width, "m", "Width of a fat scan (free corridor)")
          .range(0.5, 50)
          .add("min_choice", &P::min_choice, "m", "Shortest fat scan that is a choice")
          .range(0.5, 100)
          .add("region_margin", &P::region_margin, "m", "Edges stay this far inside the region")
          .range(0, 100)
          .add("goal_radius", &P::goal_radius, "m", "A goal this close is reached")
          .range(0.2, 100)
          .add("home_radius", &P::home_radius, "m", "Home this close is reached")
          .range(0.2, 100)
          .add("grid_resolution", &P::grid_resolution, "m", "Cell size of the occupancy grid of what the laser saw")
          .range(0.1, 5)
          .add("free_range", &P::free_range, "m",
               "Beams clear grid cells at most this far (about the range at which walls get mapped)")
          .range(1, 200)
          .add("inflation", &P::inflation, "m", "Paths through the grid keep this far from occupied cells")
          .range(0, 10)
          .add("ground_clearance", &P::ground_clearance, "m",
               "Laser returns lower than this above the ground under the robot (by pitch and roll) are the ground")
          .range(-1, 10);
  return table;
}

}  // namespace wallslam::explore
