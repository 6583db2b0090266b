#include "scan_matcher_parameters.hpp"

namespace wallslam::filters {

const core::ParamTable<ScanMatcherOptions>& matcher_params() {
  using O = ScanMatcherOptions;
  static const auto table =
      core::ParamTable<O>()
          .add("enabled", &O::enabled, "", "false: the dead-reckoned motion is passed on unchanged (to compare)")
          .add("only_odometry_heading", &O::only_odometry_heading, "",
               "Refine only motions whose turn is the odometry's alone (no IMU, or an IMU outage): a gyro's turn is "
               "better than a scan match's")
          .add("max_range", &O::max_range, "m", "Points further away are not matched (their bearing error grows with range)")
          .range(0.5, 1000)
          .add("gate_chi2", &O::gate_chi2, "",
               "A match further than this (chi-square, 3 dof; 25 = 99.998 %) from the dead-reckoned motion is refused")
          .range(0, 1e6)
          .add("window_scans", &O::window_scans, "",
               "A scan is matched on this many scans before it, each where the matched motions put it (1: the scan "
               "before alone)")
          .range(1, 1000)
          .add("learn_noise", &O::learn_noise, "",
               "Scale the dead reckoning's variances, axis by axis, by how far the motions were from the matches "
               "(motion_noise_scale.hpp); false: the profile's as given")
          .add("noise_window", &O::noise_window, "matches", "Matches those scales are learned over")
          .range(10, 1000000)
          .add("noise_scale_min", &O::noise_scale_min, "",
               "Smallest variance scale learned (1: the profile is a floor; below 1 a log may also lower it)")
          .range(1e-3, 1)
          .add("noise_scale_max", &O::noise_scale_max, "", "Largest variance scale learned")
          .range(1, 1e4);
  return table;
}

const core::ParamTable<IcpOptions>& icp_params() {
  using O = IcpOptions;
  static const auto table =
      core::ParamTable<O>()
          .add("max_distance", &O::max_distance, "m", "Correspondence distance of the first iterations")
          .range(0.01, 100)
          .add("min_distance", &O::min_distance, "m", "Correspondence distance the match shrinks to")
          .range(0.005, 100)
          .add("max_iterations", &O::max_iterations, "", "Gauss-Newton iterations at most")
          .range(1, 1000)
          .add("point_sigma", &O::point_sigma, "m", "A point's distance from its line (noise)")
          .range(1e-4, 10)
          .add("effective_points", &O::effective_points, "",
               "The scans count as at most this many independent points (neighbouring residuals are correlated)")
          .range(1, 1e6)
          .add("normal_neighbours", &O::normal_neighbours, "", "Neighbours on each side (beam order) that fix a point's line")
          .range(1, 50)
          .add("normal_radius", &O::normal_radius, "m", "How far apart consecutive points of one line may lie")
          .range(0.01, 100)
          .add("normal_radius_per_m", &O::normal_radius_per_m, "m/m", "...plus this much per metre of range")
          .range(0, 10)
          .add("max_line_residual", &O::max_line_residual, "m", "How straight those neighbours must be")
          .range(1e-4, 10)
          .add("min_matches", &O::min_matches, "", "Fewer matched points: the motion stays dead reckoning")
          .range(3, 1000000)
          .add("min_match_fraction", &O::min_match_fraction, "", "Matched share of the points, or dead reckoning")
          .range(0, 1);
  return table;
}

}  // namespace wallslam::filters
