#pragma once
// What the explorer knows of its surroundings: the obstacle memories of the
// laser and the sonar (robot frame, carried along by the motion), the
// occupancy grid of everything the laser saw (map frame), and the scans
// waiting for their SLAM pose. Fed by the node's scan, sonar and pose
// messages; read by the motion control, the way home and the strategies.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "choices.hpp"
#include "obstacle_memory.hpp"
#include "occupancy_grid.hpp"
#include "wallslam/geometry/pose2.hpp"
#include "wallslam/messages.hpp"

namespace wallslam::explore {

using geometry::Pose2;

struct SurroundingsOptions {
  Region grid_area;            // map frame
  GridOptions grid;
  double laser_range = 40;     // m: the laser memory's reach
  double sonar_range = 5;      // m: the sonar memory's reach
  double body_reach = 0.75;    // m: what the body's corners sweep turning on the spot, and a margin
  double ground_clearance = 0.15;  // m: returns lower above the ground are the ground
  double fat_width = 3;        // m
  double fat_length = 40;      // m: longest fat scan
};

class Surroundings {
 public:
  explicit Surroundings(const SurroundingsOptions& o);

  // A scan waits here until the SLAM pose of its time arrives.
  void hold_scan(const core::msgs::laser_scan_t& scan);
  // Each sonar's cone now holds its echo or nothing; echoes also mark the
  // grid (at the latest pose).
  void insert_sonar(const core::msgs::sonar_ring_t& sonar);
  // The SLAM pose of a scan: the memories are carried by the motion since
  // the last pose, then the scan of this time (if held) goes in.
  void observe_pose(const Pose2& pose, const core::msgs::pose_t& m);

  // Laser and sonar memories together, robot frame.
  std::vector<Vec2> obstacles() const;
  const ObstacleMemory& laser() const { return laser_; }
  const ObstacleMemory& sonar() const { return sonar_; }
  // Fat scans all round (the node's width, or `width`).
  std::vector<double> fat_scans_around() const;
  std::vector<double> fat_scans_around(double width) const;
  double fat_step() const { return fat_step_; }
  const OccupancyGrid& grid() const { return grid_; }
  int64_t ground_returns() const { return ground_returns_; }

 private:
  void insert_scan(const Pose2& pose, const core::msgs::pose_t& m, const core::msgs::laser_scan_t& s);
  void mark_sonar_echoes(const core::msgs::sonar_ring_t& m);

  SurroundingsOptions o_;
  ObstacleMemory laser_, sonar_;
  OccupancyGrid grid_;
  std::map<int64_t, core::msgs::laser_scan_t> scans_;  // waiting for their pose
  std::optional<Pose2> last_pose_;
  double fat_step_ = 0.0174533;
  int64_t ground_returns_ = 0;
};

}  // namespace wallslam::explore
