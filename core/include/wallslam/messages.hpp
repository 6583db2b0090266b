#pragma once
// Every message type, plus checks that the length fields of LCM arrays match
// their vectors (lcm-gen's encoders trust the length fields).

#include <stdexcept>
#include <string>

#include "wallslam_msgs/cmd_vel_t.hpp"
#include "wallslam_msgs/control_t.hpp"
#include "wallslam_msgs/decision_point_t.hpp"
#include "wallslam_msgs/explorer_state_t.hpp"
#include "wallslam_msgs/ground_truth_t.hpp"
#include "wallslam_msgs/imu_t.hpp"
#include "wallslam_msgs/landmark_observations_t.hpp"
#include "wallslam_msgs/laser_scan_t.hpp"
#include "wallslam_msgs/map_point_t.hpp"
#include "wallslam_msgs/map_t.hpp"
#include "wallslam_msgs/map_wall_t.hpp"
#include "wallslam_msgs/motion_t.hpp"
#include "wallslam_msgs/odometry_t.hpp"
#include "wallslam_msgs/pose_corrections_t.hpp"
#include "wallslam_msgs/pose_prior_t.hpp"
#include "wallslam_msgs/pose_t.hpp"
#include "wallslam_msgs/removed_wall_t.hpp"
#include "wallslam_msgs/sim_status_t.hpp"
#include "wallslam_msgs/sonar_ring_t.hpp"
#include "wallslam_msgs/trigger_t.hpp"
#include "wallslam_msgs/wall_observation_t.hpp"
#include "wallslam_msgs/wall_observations_t.hpp"

namespace wallslam::core {

namespace msgs = ::wallslam_msgs;

void throw_count_mismatch(const char* type, const char* field);

template <class Msg>
inline void check_array_counts(const Msg&) {}

#define WALLSLAM_CHECK_COUNT(msg, count, vec)                                       \
  if (static_cast<std::size_t>((msg).count) != (msg).vec.size())                   \
  throw_count_mismatch(std::decay_t<decltype(msg)>::getTypeName(), #vec)

inline void check_array_counts(const msgs::laser_scan_t& m) {
  WALLSLAM_CHECK_COUNT(m, nranges, ranges);
}
inline void check_array_counts(const msgs::sonar_ring_t& m) {
  WALLSLAM_CHECK_COUNT(m, n, sensor_x);
  WALLSLAM_CHECK_COUNT(m, n, sensor_y);
  WALLSLAM_CHECK_COUNT(m, n, sensor_yaw);
  WALLSLAM_CHECK_COUNT(m, n, ranges);
}
inline void check_array_counts(const msgs::map_t& m) {
  WALLSLAM_CHECK_COUNT(m, npoints, points);
  WALLSLAM_CHECK_COUNT(m, nwalls, walls);
  WALLSLAM_CHECK_COUNT(m, nremoved, removed);
}
inline void check_array_counts(const msgs::pose_prior_t& m) {
  WALLSLAM_CHECK_COUNT(m, nwalls, wall_id);
  WALLSLAM_CHECK_COUNT(m, nwalls, x0);
  WALLSLAM_CHECK_COUNT(m, nwalls, y0);
  WALLSLAM_CHECK_COUNT(m, nwalls, x1);
  WALLSLAM_CHECK_COUNT(m, nwalls, y1);
}
inline void check_array_counts(const msgs::pose_corrections_t& m) {
  WALLSLAM_CHECK_COUNT(m, nposes, poses);
}
inline void check_array_counts(const msgs::wall_observations_t& m) {
  WALLSLAM_CHECK_COUNT(m, nwalls, walls);
}
inline void check_array_counts(const msgs::landmark_observations_t& m) {
  WALLSLAM_CHECK_COUNT(m, n, id);
  WALLSLAM_CHECK_COUNT(m, n, range);
  WALLSLAM_CHECK_COUNT(m, n, bearing);
}
inline void check_array_counts(const msgs::explorer_state_t& m) {
  WALLSLAM_CHECK_COUNT(m, npoints, points);
}
inline void check_array_counts(const msgs::control_t& m) {
  WALLSLAM_CHECK_COUNT(m, nnames, names);
}

#undef WALLSLAM_CHECK_COUNT

}  // namespace wallslam::core
