#pragma once
// A CARMEN or DP-SLAM log whose front laser's mount is not stated: the
// mount estimated from its turns in place (laser_mount_estimate.hpp) and,
// when clearly off the turning axis, given to its scans. The same for
// `wallslam import-carmen` and the carmen_player source.

#include "carmen_timeline.hpp"
#include "laser_mount_estimate.hpp"

namespace wallslam::filters {

struct UnstatedMount {
  int scans = 0;  // front scans whose mount the log does not state (0: nothing estimated)
  int turns = 0;  // consecutive pairs of them that are turns in place
  LaserMountEstimate estimate;
  bool applied = false;  // the scans now carry the estimate
};

UnstatedMount place_unstated_laser(carmen::Timeline& timeline, const LaserMountOptions& options = {});

// One line for the user: what was estimated and whether it was used.
std::string describe(const UnstatedMount& m);

}  // namespace wallslam::filters
