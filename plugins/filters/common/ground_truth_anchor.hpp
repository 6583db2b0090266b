#pragma once
// A filter's `anchor` setting: `ground_truth` starts its frame at the first
// true pose (simulations: the map and path in the world's frame, so they
// can be drawn on the survey and compared without alignment).

#include <optional>
#include <string>

#include "wallslam/geometry/pose2.hpp"
#include "wallslam/plugin.hpp"

namespace wallslam::filters {

class GroundTruthAnchor {
 public:
  // The `anchor` choice and the optional ground_truth port; `otherwise`
  // says where the frame is without it.
  static void declare(core::PluginSpec& spec, const std::string& otherwise);

  // Subscribes when anchor=ground_truth (throws std::invalid_argument when
  // the ground_truth port is not wired). Keeps its address: a member of
  // the node.
  explicit GroundTruthAnchor(core::NodeContext& ctx);
  GroundTruthAnchor(const GroundTruthAnchor&) = delete;
  GroundTruthAnchor& operator=(const GroundTruthAnchor&) = delete;

  bool wanted() const { return wanted_; }
  // The first true pose, once one has arrived.
  const std::optional<geometry::Pose2>& pose() const { return pose_; }

 private:
  bool wanted_ = false;
  std::optional<geometry::Pose2> pose_;
};

}  // namespace wallslam::filters
