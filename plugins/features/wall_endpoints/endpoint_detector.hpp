#pragma once
// Whether each end of each wall seen in a scan is a real endpoint (paper §V):
//  - a corner: another wall of the scan ends at the same place (the two lines
//    meet within corner_distance of both their ends), or
//  - a free end: the beam just past the end sees far behind the wall's line
//    (a depth jump), or nothing at all, at a height where walls are walls
//    (not where a tilted scan passes over a wall's top);
// or only where the view stops (END_OPEN): the scan's edge, max range, a
// grazing view, or something nearer occluding the rest of the wall. Real ends
// get the bearing of the end and its variance.

#include <vector>

#include "scan_points.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/messages.hpp"

namespace wallslam::features {

// The defaults are the wall_endpoints plugin's (its angles in degrees).
struct EndpointOptions {
  double depth_jump = 0.5;          // m behind the line's extension
  double corner_distance = 0.4;     // m
  double corner_min_angle = geometry::deg2rad(30.0);  // rad between two walls meeting at a corner
  double max_incidence = geometry::deg2rad(75.0);     // rad between beam and wall normal
  double max_range_fraction = 0.9;  // of the laser's range
  int skip_invalid = 2;             // invalid beams skipped past an end
  double bearing_noise = geometry::deg2rad(0.15);     // rad, 1-sigma floor of an end's bearing
  // A free end is trusted only where the beam meets the wall between the
  // ground under the robot and this height above it: higher up (or below the
  // robot's ground, looking down from a rise) the tilted scan plane may just
  // be leaving the wall over its top or under its base.
  double max_end_height = 2.0;      // m above the laser
};

struct EndpointStats {
  int corners = 0, free_ends = 0, open_ends = 0;
};

// Sets end_real, end_kind, end_bearing, end_var and corner_with of every wall
// (and moves a corner's end to the corner). `scan` is the same scan,
// projected with the walls' tilt.
EndpointStats detect_endpoints(const ScanPoints& scan, std::vector<core::msgs::wall_observation_t>& walls,
                               const EndpointOptions& options = {});

}  // namespace wallslam::features
