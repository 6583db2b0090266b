#include "scan_points.hpp"

#include <Eigen/LU>
#include <cmath>

#include "wallslam/geometry/tilt.hpp"

namespace wallslam::features {

ScanPoints ScanPoints::from_scan(const core::msgs::laser_scan_t& scan, double pitch, double roll) {
  ScanPoints s;
  s.angle_increment = scan.angle_increment;
  s.range_max = scan.range_max;
  s.pitch = pitch;
  s.roll = roll;
  s.mount_yaw = scan.sensor_pose[3];
  s.laser_height = scan.sensor_pose[2];
  // Scan plane -> robot plane (mount yaw) -> horizontal (inverse tilt map).
  s.h_from_raw = geometry::tilt_map_inverse(pitch, roll) * geometry::rot2(s.mount_yaw);
  s.raw_from_h = s.h_from_raw.inverse();
  const int n = static_cast<int>(scan.ranges.size());
  s.beams.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    ScanPoint& p = s.beams[static_cast<std::size_t>(i)];
    p.beam = i;
    p.bearing = scan.angle_min + i * static_cast<double>(scan.angle_increment);
    p.dir_h = (s.h_from_raw * Vec2(std::cos(p.bearing), std::sin(p.bearing))).normalized();
    const double r = scan.ranges[static_cast<std::size_t>(i)];
    p.range = r;
    if (!std::isfinite(r) || r <= scan.range_min || r <= 0) {
      ++s.invalid_count;
      continue;
    }
    if (r >= scan.range_max * 0.9999) {
      p.no_return = true;
      continue;
    }
    p.valid = true;
    ++s.valid_count;
    p.raw = Vec2(r * std::cos(p.bearing), r * std::sin(p.bearing));
    p.h = s.h_from_raw * p.raw;
    p.weight = p.h.norm();
    const Vec2 robot_plane = geometry::rot2(s.mount_yaw) * p.raw;
    p.height = geometry::plane_height(robot_plane.x(), robot_plane.y(), pitch, roll);
  }
  return s;
}

}  // namespace wallslam::features
