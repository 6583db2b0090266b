// ekf: wall SLAM with the full extended Kalman filter (see README.md).

#include "ekf_backend.hpp"
#include "slam_node.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::filters {

class EkfNode : public filters::SlamNode {
 public:
  static core::PluginSpec spec() {
    core::PluginSpec s("ekf", core::PluginKind::Filter,
                       "Wall and landmark SLAM with the full EKF over the pose and every map point "
                       "(the reference the compressed filter must equal)");
    filters::add_slam_node_interface(s);
    return s;
  }

  explicit EkfNode(core::NodeContext& ctx) : SlamNode(ctx, [] { return std::make_unique<EkfBackend>(); }) {}
};

}  // namespace wallslam::filters

WALLSLAM_PLUGIN(wallslam::filters::EkfNode)
