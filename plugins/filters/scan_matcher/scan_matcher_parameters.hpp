#pragma once
// The scan matcher's parameters, declared once: the node's own and the
// ICP's (point_to_line_icp.hpp), each bound to its options field.

#include "point_to_line_icp.hpp"
#include "wallslam/param_table.hpp"

namespace wallslam::filters {

struct ScanMatcherOptions {
  bool enabled = true;
  bool only_odometry_heading = true;  // refine only turns without a gyro
  double max_range = 30;              // m
  double gate_chi2 = 25;              // 3 dof, 99.998 % (the matches are checked by their pairs as well)
  int window_scans = 3;               // a scan is matched on this many scans before it
  bool learn_noise = true;            // scale the dead reckoning's variances by what the matches show
  int noise_window = 50;              // matches they are learned over
  double noise_scale_min = 1;         // the profile is a floor: learned scales only raise it
  double noise_scale_max = 25;
};

const core::ParamTable<ScanMatcherOptions>& matcher_params();
const core::ParamTable<IcpOptions>& icp_params();

}  // namespace wallslam::filters
