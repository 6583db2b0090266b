#pragma once
// Wall observations made up for the wall SLAM's unit tests: what a level
// laser at the robot's centre would report of a world segment.

#include <cmath>
#include <utility>
#include <vector>

#include "wallslam/messages.hpp"

namespace wall_scenes {

namespace msgs = wallslam::core::msgs;

using Vec = Eigen::Vector2d;

// The observation of the world segment a-b from `pose` (level laser at
// the robot's centre), with a small line covariance.
inline msgs::wall_observation_t observe(const Eigen::Vector3d& pose, const Vec& a, const Vec& b, int map_id,
                                        bool is_new) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  auto local = [&](const Vec& p) {
    const Vec d = p - pose.head<2>();
    return Vec(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  const Vec p0 = local(a), p1 = local(b);
  const Vec t = (p1 - p0).normalized();
  Vec n(-t.y(), t.x());
  double rho = n.dot(p0);
  if (rho < 0) {
    n = -n;
    rho = -rho;
  }
  msgs::wall_observation_t w{};
  w.map_id = map_id;
  w.track_id = -1;
  w.is_new_wall = is_new;
  w.rho = rho;
  w.alpha = std::atan2(n.y(), n.x());
  w.cov[0] = 1e-4;
  w.cov[3] = 1e-5;
  w.x0 = p0.x();
  w.y0 = p0.y();
  w.x1 = p1.x();
  w.y1 = p1.y();
  w.npoints = 50;
  w.length = static_cast<float>((p1 - p0).norm());
  for (int e = 0; e < 2; ++e) w.corner_with[e] = -1;
  return w;
}

inline msgs::wall_observations_t scan(int64_t utime, std::vector<msgs::wall_observation_t> walls) {
  msgs::wall_observations_t s{};
  s.utime = utime;
  s.sensor_pose[2] = 0.4;
  s.walls = std::move(walls);
  s.nwalls = static_cast<int32_t>(s.walls.size());
  return s;
}

// A motion of nothing with the given position and heading sigma.
inline msgs::motion_t stay(int64_t utime, double sigma_xy, double sigma_theta) {
  msgs::motion_t m{};
  m.utime = utime;
  m.prev_utime = utime - 200000;
  m.cov[0] = m.cov[4] = sigma_xy * sigma_xy;
  m.cov[8] = sigma_theta * sigma_theta;
  return m;
}

}  // namespace wall_scenes
