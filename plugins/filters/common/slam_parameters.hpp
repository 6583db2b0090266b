#pragma once
// The SLAM filters' parameters, each declared once and bound to the field
// of the options struct that holds its default: the wall-SLAM front end
// (WallSlamOptions), the heading-bias learning (HeadingBiasOptions) and the
// node's own start and output settings (SlamNodeOptions) and what it
// calls a failed run (SlamHealthOptions).

#include <string>
#include <vector>

#include "feature_repair.hpp"
#include "heading_bias_observer.hpp"
#include "slam_health.hpp"
#include "wall_slam.hpp"
#include "wallslam/param_table.hpp"

namespace wallslam::filters {

struct SlamNodeOptions {
  std::vector<double> initial_pose{0, 0, 0};   // m, m, rad
  std::vector<double> initial_sigma{0, 0, 0};  // m, m, deg
  std::string trace_file;                      // empty: no trace
  int map_every = 0;                           // scans; 0: only at the end
};

const core::ParamTable<WallSlamOptions>& wall_slam_params();
const core::ParamTable<HeadingBiasOptions>& heading_bias_params();
const core::ParamTable<SlamNodeOptions>& slam_node_params();
const core::ParamTable<SlamHealthOptions>& slam_health_params();
const core::ParamTable<RepairOptions>& repair_params();
const core::ParamTable<SmootherOptions>& smoother_params();

}  // namespace wallslam::filters
