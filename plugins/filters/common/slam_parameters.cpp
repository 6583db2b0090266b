#include "slam_parameters.hpp"

namespace wallslam::filters {

using O = WallSlamOptions;

const core::ParamTable<WallSlamOptions>& wall_slam_params() {
  static const auto table =
      core::ParamTable<O>()
          .choice("init_method", &O::init,
                  {{"full", InitMethod::Full}, {"paper", InitMethod::Paper}, {"large_variance", InitMethod::LargeVariance}},
                  "How new wall ends enter the state: full (correlated with everything through the pose), "
                  "paper (scan-fit plus pose variance, pose correlation only), large_variance (consistent, forgets "
                  "the first view)")
          .add("large_variance", &O::large_variance, "m^2", "Variance of new points for init_method=large_variance")
          .range(1e-6, 1e6)
          .add("gate_chi2", &O::gate_chi2, "", "Walls: Mahalanobis gate (2 dof; 13.8 = 99.9 %)")
          .range(0.1, 1000)
          .add("endpoint_gate_chi2", &O::bearing_gate_chi2, "", "Endpoint bearings: Mahalanobis gate (1 dof)")
          .range(0.1, 1000)
          .add("rho_noise_floor", &O::rho_noise_floor, "m", "Added (as a sigma) to each observed wall distance")
          .range(0, 10)
          .add("alpha_noise_floor_deg", &O::alpha_noise_floor_deg, "deg",
               "Added (as a sigma) to each observed wall angle and end bearing")
          .range(0, 45)
          .add("unseen_end_sigma", &O::unseen_end_sigma, "m",
               "Sigma along the wall of a new wall's ends that were not seen as real")
          .range(0.01, 100)
          .add("use_endpoints", &O::use_endpoints, "", "Update with the bearings of real wall ends")
          .add("extend_walls", &O::extend_walls, "", "Move a wall's open ends out to what was seen of it")
          .add("min_new_wall_length", &O::min_new_wall_length, "m", "Shortest new wall added to the map")
          .range(0, 100)
          .add("corner_reuse_distance", &O::corner_reuse_distance, "m",
               "A new wall's corner joins an existing endpoint this close")
          .range(0, 10)
          .add("association_overlap", &O::association_overlap, "m",
               "An observed extent may lie this far beyond a map wall's ends")
          .range(0, 50)
          .add("max_innovation_m", &O::max_innovation_m, "m",
               "A wall observed further than this from its prediction is no match, whatever the covariance")
          .range(0.01, 100)
          .add("max_innovation_deg", &O::max_innovation_deg, "deg",
               "A wall observed at an angle further than this from its prediction is no match")
          .range(0.1, 180)
          .add("skip_ambiguous", &O::skip_ambiguous, "",
               "An observation with two map walls inside the gate (nearest-neighbour search) is not used")
          .add("joint_compatibility", &O::joint_compatibility, "",
               "A scan's associations must be jointly compatible; the worst is dropped until they are")
          .add("fuse_pieces", &O::fuse_pieces, "",
               "An observation that fits a wall another observation of the scan matched is merged into it (false: "
               "it is skipped, or starts a second wall on the line)")
          .add("relocalise_sigma", &O::relocalise_sigma, "m",
               "Above this position sigma a scan's associations count only if two walls at an angle pin the pose")
          .range(0, 1000)
          .add("relocalise_min_angle_deg", &O::relocalise_min_angle_deg, "deg",
               "The angle between the two walls that pin an uncertain pose")
          .range(0, 90)
          .add("relocalise_patience_s", &O::relocalise_patience_s, "s",
               "Relocalising this long, mapping goes on from the uncertain pose (0: never)")
          .range(0, 1e6)
          .add("diverged_scans", &O::diverged_scans, "scans",
               "This many scans in a row whose proposed map walls (two at least) all fail: the filter has lost "
               "track, says so, and re-localises (0: never judged)")
          .range(0, 1e6)
          .add("scan_doubt_max_m", &O::scan_doubt_max_m, "m",
               "A scan whose proposed map walls (two at least, at an angle or on both sides) all fail, but one pose "
               "correction this small fits: the pose's covariance grows by it, on motions whose turn is the "
               "odometry's alone (0: never)")
          .range(0, 100)
          .add("scan_doubt_max_deg", &O::scan_doubt_max_deg, "deg", "... and whose turn is at most this")
          .range(0, 180)
          .add("scan_doubt_max_step", &O::scan_doubt_max_step, "m",
               "... after a motion this short at most (a turn in place, a standstill)")
          .range(0, 1000)
          .add("diverged_position_sigma", &O::diverged_position_sigma, "m",
               "Position sigma added then; doubled each further time with no update between, up to "
               "relocalise_sigma")
          .range(0, 1000)
          .add("diverged_heading_sigma_deg", &O::diverged_heading_sigma_deg, "deg", "Heading sigma added then")
          .range(0, 180)
          .add("prior_range", &O::prior_range, "m", "Map walls within this distance go into the prior")
          .range(0, 1000)
          .add("lost_sigma", &O::lost_sigma, "m", "Position sigma beyond which the pose is reported lost")
          .range(0, 1e4)
          .add("right_angle_tolerance_deg", &O::right_angle_tolerance_deg, "deg",
               "A new wall this close to parallel or perpendicular to the map's first long wall is measured as "
               "exactly that, once (0: off)")
          .range(0, 45)
          .add("right_angle_sigma_deg", &O::right_angle_sigma_deg, "deg", "Sigma of that right-angle measurement")
          .range(0.01, 45)
          .add("right_angle_gate_chi2", &O::right_angle_gate_chi2, "",
               "Right angles: Mahalanobis gate (1 dof; 10.8 = 99.9 %): a wall further off square than this, given "
               "the uncertainty of its angle and of the heading, is not measured as square")
          .range(0.01, 1000)
          .add("right_angle_min_length", &O::right_angle_min_length, "m",
               "Walls shorter than this are neither the axis nor squared to it")
          .range(0, 1000)
          .add("right_angle_observations", &O::right_angle_observations, "",
               "Walls seen but not in the map measure the heading against the axis wall too, once per tracked line")
          .add("right_angle_doubt_count", &O::right_angle_doubt_count, "lines",
               "This many refused right-angle measurements of distinct lines that agree (one side, within half "
               "the tolerance) grow the heading's variance by their mean squared, and the last is measured "
               "again; only while the turn is the odometry's alone, without a gyro (0: never)")
          .range(0, 1000)
          .add("right_angle_doubt_scans", &O::right_angle_doubt_scans, "scans",
               "... all within this many scans")
          .range(1, 1e6)
          .add("map_without_tilt", &O::map_without_tilt, "",
               "Scans whose pitch and roll are unknown (IMU outage) add walls too (false: they only update mapped "
               "walls; the ground on a slope looks like a wall)")
          .add("bad_wall_scans", &O::bad_wall_scans, "scans",
               "A map wall that other walls are seen through in this many scans, and in more than it was seen "
               "itself since, is judged not there (0: never)")
          .range(0, 1e6)
          .add("see_through_share", &O::see_through_share, "",
               "... and over at least this share of its length, over those scans")
          .range(0, 1)
          .add("see_through_margin", &O::see_through_margin, "m",
               "A ray counts as through a wall this far inside its ends and ending this far beyond it")
          .range(0, 100)
          .add("see_through_width", &O::see_through_width, "m",
               "The rays must cross this much of the wall (wider than a door)")
          .range(0, 1000)
          .add("see_through_max_rise", &O::see_through_max_rise, "m",
               "A ray risen more than this where it crosses a wall (tilted scan plane) may pass over it, and a "
               "wall is not judged from more than this above or below where it was last seen")
          .range(0, 1000)
          .add("removed_wall_distance", &O::removed_wall_distance, "m",
               "Observations this close to a removed wall's line, along its extent, are not used")
          .range(0, 100)
          .add("landmark_gate_chi2", &O::landmark_gate_chi2, "", "Landmarks without an id: Mahalanobis gate (2 dof)")
          .range(0.1, 1000)
          .add("landmark_range_floor", &O::landmark_range_floor, "m", "Smallest landmark range sigma")
          .range(0, 100)
          .add("landmark_bearing_floor_deg", &O::landmark_bearing_floor_deg, "deg", "Smallest landmark bearing sigma")
          .range(0, 90);
  return table;
}

const core::ParamTable<HeadingBiasOptions>& heading_bias_params() {
  using H = HeadingBiasOptions;
  static const auto table =
      core::ParamTable<H>()
          .add("heading_bias_time_constant", &H::time_constant, "s",
               "Learn the dead reckoning's heading-rate bias from the map's heading corrections over about this "
               "long, and take it off each motion (0: off)")
          .range(0, 1e5)
          .add("heading_bias_max_deg_s", &H::max_rate_deg_s, "deg/s",
               "Largest heading-rate bias learned (and per-scan correction used)")
          .range(1e-6, 10);
  return table;
}

const core::ParamTable<SlamNodeOptions>& slam_node_params() {
  using N = SlamNodeOptions;
  static const auto table =
      core::ParamTable<N>()
          .add("initial_pose", &N::initial_pose, "m, m, rad", "Pose at the first scan")
          .size(3)
          .range(-1e7, 1e7)
          .add("initial_sigma", &N::initial_sigma, "m, m, deg",
               "Sigma of the initial pose (0: the map frame is the start pose)")
          .size(3)
          .range(0, 1e4)
          .add("trace_file", &N::trace_file, "",
               "If set, every measurement update as CSV (t,kind,feature,nu0,nu1,nis,accepted; output folder)")
          .add("map_every", &N::map_every, "scans", "Publish the map every this many scans (0: only at the end)")
          .range(0, 1e6);
  return table;
}

const core::ParamTable<SlamHealthOptions>& slam_health_params() {
  using H = SlamHealthOptions;
  static const auto table =
      core::ParamTable<H>()
          .add("min_localised_share", &H::min_localised_share, "",
               "The run fails when fewer than this share of its scans (of at least 50) were updated by a "
               "measurement: its trajectory is dead reckoning (0: never fails)")
          .range(0, 1);
  return table;
}

const core::ParamTable<RepairOptions>& repair_params() {
  using R = RepairOptions;
  static const auto table =
      core::ParamTable<R>()
          .add("repair", &R::enabled, "",
               "A wall judged bad is undone: back to the last checkpoint before it entered the map, and the "
               "motions and observations since replayed without it (off: it is only taken out of the map)")
          .add("repair_checkpoint_s", &R::checkpoint_every_s, "s", "Input time between copies of the whole state")
          .range(0.1, 1e6)
          .add("repair_window_s", &R::window_s, "s", "How far back a repair can go")
          .range(0, 1e6)
          .add("repair_max_states", &R::max_states, "states",
               "Beyond this many states no copies are kept (each costs the covariance): repairs are in place")
          .range(0, 1e7);
  return table;
}

const core::ParamTable<SmootherOptions>& smoother_params() {
  using S = SmootherOptions;
  static const auto table =
      core::ParamTable<S>()
          .add("smooth", &S::enabled, "",
               "At the end of the run every scan's pose is re-estimated against the final map from the motions and "
               "the measurements the filter applied, and goes out as a correction (the written trajectory is then "
               "the smoothed one; off: each pose as the filter had it then)")
          .add("smooth_iterations", &S::max_iterations, "", "Most Gauss-Newton iterations of the smoothing")
          .range(1, 1000)
          .add("smooth_huber_sigmas", &S::huber_sigmas, "sigmas",
               "Measurements further than this from the final map weigh as a linear loss in the smoothing")
          .range(0.1, 100);
  return table;
}

}  // namespace wallslam::filters
