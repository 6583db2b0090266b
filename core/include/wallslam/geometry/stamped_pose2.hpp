#pragma once
// Planar poses with their times, as sinks collect them from pose and
// ground-truth messages.

#include <cstdint>
#include <vector>

#include "wallslam/geometry/pose2.hpp"

namespace wallslam::geometry {

struct StampedPose2 {
  int64_t utime = 0;  // us
  Pose2 pose;
};

// The rigid motion that puts the path's first pose on the true pose nearest
// to it in time (identity when either is empty): a path in its own start
// frame drawn in the world's.
Pose2 first_pose_alignment(const std::vector<StampedPose2>& path, const std::vector<StampedPose2>& truth);

// The poses' positions, in order (paths to draw).
std::vector<Eigen::Vector2d> positions(const std::vector<StampedPose2>& poses);

}  // namespace wallslam::geometry
