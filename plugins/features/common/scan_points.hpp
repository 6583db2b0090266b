#pragma once
// One laser scan as points, in two frames:
//  - raw: the laser's own scan plane (u along the laser axis, v to its left),
//    which is where the laser measures and where walls are reported;
//  - horizontal (H): the level frame at the laser's horizontal position, x
//    along the robot's heading. The tilt map M0(pitch, roll) relates them
//    (ALGORITHMS §5): a vertical wall's trace in the scan plane is M0 times
//    its horizontal trace. Searches, tracking and the new-wall tests work in
//    H, where walls keep their metric shape whatever the tilt.

#include <Eigen/Core>
#include <vector>

#include "wallslam/messages.hpp"

namespace wallslam::features {

using Vec2 = Eigen::Vector2d;

struct ScanPoint {
  int beam = 0;
  double range = 0;    // m, as measured
  double bearing = 0;  // rad, in the scan plane
  Vec2 raw{0, 0};      // scan-plane coordinates
  Vec2 h{0, 0};        // horizontal-frame coordinates
  Vec2 dir_h{1, 0};    // unit direction of the beam in the horizontal frame
  double height = 0;   // m, of the point above the laser (from the tilt)
  double weight = 0;   // Hough vote: the horizontal range
  bool valid = false;      // a finite return inside (range_min, range_max)
  bool no_return = false;  // range_max or beyond: nothing was hit
};

struct ScanPoints {
  std::vector<ScanPoint> beams;  // one per beam, valid or not
  double angle_increment = 0;
  double range_max = 0;
  double pitch = 0, roll = 0;
  double mount_yaw = 0;
  double laser_height = 0;  // m, the laser's height on the robot (sensor pose z)
  Eigen::Matrix2d raw_from_h = Eigen::Matrix2d::Identity();  // q = A p
  Eigen::Matrix2d h_from_raw = Eigen::Matrix2d::Identity();  // p = A^-1 q
  int valid_count = 0;
  int invalid_count = 0;  // NaN, inf, <= range_min

  static ScanPoints from_scan(const core::msgs::laser_scan_t& scan, double pitch, double roll);
  int size() const { return static_cast<int>(beams.size()); }
};

}  // namespace wallslam::features
