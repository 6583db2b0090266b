// cekf: wall SLAM with the compressed EKF and a chain of local maps (see
// README.md).

#include "cekf_backend.hpp"
#include "slam_node.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::filters {

class CekfNode : public filters::SlamNode {
 public:
  static core::PluginSpec spec() {
    core::PluginSpec s("cekf", core::PluginKind::Filter,
                       "Wall and landmark SLAM with the compressed EKF: a visible map updated at constant cost, "
                       "older maps as a chain of local maps, single-feature move-up, global updates on demand");
    filters::add_slam_node_interface(s);
    s.param("visible_map_max_walls", 40, "walls", "Begin a new visible map when it holds this many walls' points")
        .min(1);
    s.param("max_chain_depth", 12, "maps", "Local maps below the visible map before a global update").min(1);
    s.param("global_update_period", 0.0, "s", "Also do a global update this often (0: never on a timer)").min(0);
    return s;
  }

  explicit CekfNode(core::NodeContext& ctx) : SlamNode(ctx, [&ctx] { return make_backend(ctx.params()); }) {
    period_us_ = static_cast<int64_t>(ctx.params().get_double("global_update_period") * 1e6);
  }

 private:
  static std::unique_ptr<filters::FilterBackend> make_backend(const core::Params& p) {
    CekfOptions o;
    // Two points per wall, the shared corners notwithstanding.
    o.visible_map_max_points = 2 * static_cast<int>(p.get_int("visible_map_max_walls"));
    o.max_chain_depth = static_cast<int>(p.get_int("max_chain_depth"));
    return std::make_unique<CekfBackend>(o);
  }

  void after_scan(int64_t utime) override {
    if (period_us_ <= 0) return;
    if (last_global_ < 0) last_global_ = utime;
    if (utime - last_global_ >= period_us_) {
      global_update("timer");
      last_global_ = utime;
    }
  }

  void backend_metrics(core::NodeMetrics& m) const override {
    const auto& b = static_cast<const CekfBackend&>(slam().backend());
    m.count("moved_up", b.moved_up());
    m.count("max_chain_depth", b.max_chain_depth_seen());
    m.count("visible_maps", b.visible_maps_started());
  }

  int64_t period_us_ = 0, last_global_ = -1;
};

}  // namespace wallslam::filters

WALLSLAM_PLUGIN(wallslam::filters::CekfNode)
