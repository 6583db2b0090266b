#pragma once
// The parameters every explorer has, declared once: each bound to its
// field here, whose initialiser is its default.

#include <vector>

#include "wallslam/param_table.hpp"

namespace wallslam::explore {

struct ExploreParams {
  std::vector<double> region{-1e6, -1e6, 1e6, 1e6};  // m: xmin ymin xmax ymax
  bool return_home = true;
  double max_time = 0;        // s; 0: none
  double max_distance = 0;    // m; 0: none
  double max_home_time = 900; // s
  double shell_radius = 0.9;  // m
  double laser_weight = 5;
  double sonar_weight = 1;
  double max_speed = 0.8;     // m/s
  double turn_rate = 0.6;     // rad/s
  double fat_width = 3;       // m
  double min_choice = 5;      // m
  double region_margin = 2;   // m
  double goal_radius = 1.5;   // m
  double home_radius = 1;     // m
  double grid_resolution = 0.5;  // m
  double free_range = 10;     // m
  double inflation = 0.6;     // m
  double ground_clearance = 0.15;  // m
};

const core::ParamTable<ExploreParams>& explore_params();

}  // namespace wallslam::explore
