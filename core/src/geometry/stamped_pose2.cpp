#include "wallslam/geometry/stamped_pose2.hpp"

#include <cstdlib>

namespace wallslam::geometry {

Pose2 first_pose_alignment(const std::vector<StampedPose2>& path, const std::vector<StampedPose2>& truth) {
  if (path.empty() || truth.empty()) return {};
  const StampedPose2* best = &truth.front();
  for (const auto& s : truth)
    if (std::llabs(s.utime - path.front().utime) < std::llabs(best->utime - path.front().utime)) best = &s;
  return best->pose.compose(path.front().pose.inverse());
}

std::vector<Eigen::Vector2d> positions(const std::vector<StampedPose2>& poses) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(poses.size());
  for (const auto& p : poses) out.push_back(p.pose.position());
  return out;
}

}  // namespace wallslam::geometry
