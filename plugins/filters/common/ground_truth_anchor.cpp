#include "ground_truth_anchor.hpp"

#include <stdexcept>

#include "wallslam/messages.hpp"

namespace wallslam::filters {

namespace msgs = core::msgs;

void GroundTruthAnchor::declare(core::PluginSpec& spec, const std::string& otherwise) {
  spec.choice("anchor", "none", {"none", "ground_truth"},
              "Frame: none (" + otherwise +
                  "), or the first ground-truth pose (simulations: the map in the world frame)");
  spec.subscribes_port<msgs::ground_truth_t>("ground_truth", "True poses: only the first, for anchor=ground_truth",
                                             false);
}

GroundTruthAnchor::GroundTruthAnchor(core::NodeContext& ctx) : wanted_(ctx.params().get_string("anchor") == "ground_truth") {
  if (!wanted_) return;
  if (!ctx.subscribes("ground_truth"))
    throw std::invalid_argument("node '" + ctx.name() + "': anchor=ground_truth needs the ground_truth port wired");
  ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& g) {
    if (!pose_) pose_ = geometry::Pose2{g.x, g.y, g.yaw};
  });
}

}  // namespace wallslam::filters
