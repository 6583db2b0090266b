// cekf: wall SLAM with the compressed EKF and a chain of local maps (see
// README.md).

#include "cekf_backend.hpp"
#include "slam_node.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::filters {

// The compressed filter's own parameters; the defaults are the backend's,
// but for the plain map's size (the backend's is the paper's filter).
struct CekfNodeOptions {
  // Two points per wall, the shared corners notwithstanding.
  int visible_map_max_walls = CekfOptions{}.visible_map_max_points / 2;
  // About where a plain EKF of the whole map costs as much per scan as
  // the compressed filter (mock town rawlog drive, SLAM stage: the plain
  // map of 171 points 1.3 s, compressed from the start 3.1 s; the EKF's
  // cost grows as the square of the map, so they meet near 120 walls).
  int plain_map_max_walls = 100;
  int max_chain_depth = CekfOptions{}.max_chain_depth;
  double merge_work_per_step = CekfOptions{}.merge_work_per_step;
  bool merge_in_background = CekfOptions{}.merge_in_background;
  int composed_map_max_walls = CekfOptions{}.composed_map_max_points / 2;
  double composition_work_max = CekfOptions{}.composition_work_max;
  double composition_cost_weight = CekfOptions{}.composition_cost_weight;
  double global_update_period = 0;  // s; 0: never on a timer

  CekfOptions backend() const {
    CekfOptions o;
    o.visible_map_max_points = 2 * visible_map_max_walls;
    o.plain_map_max_points = 2 * plain_map_max_walls;
    o.max_chain_depth = max_chain_depth;
    o.merge_work_per_step = merge_work_per_step;
    o.merge_in_background = merge_in_background;
    o.composed_map_max_points = 2 * composed_map_max_walls;
    o.composition_work_max = composition_work_max;
    o.composition_cost_weight = composition_cost_weight;
    return o;
  }
};

const core::ParamTable<CekfNodeOptions>& cekf_params() {
  using C = CekfNodeOptions;
  static const auto table =
      core::ParamTable<C>()
          .add("visible_map_max_walls", &C::visible_map_max_walls, "walls",
               "Begin a new visible map when it holds this many walls' points")
          .range(1, 1e5)
          .add("plain_map_max_walls", &C::plain_map_max_walls, "walls",
               "Until the first visible map holds this many walls' points, it is a plain EKF of the whole map, "
               "frozen only then (0: compressed from the start)")
          .range(0, 1e5)
          .add("max_chain_depth", &C::max_chain_depth, "maps",
               "Local maps below the visible map before the oldest two are merged")
          .range(1, 1000)
          .add("merge_work_per_step", &C::merge_work_per_step, "multiply-adds",
               "Of that merge, done per prediction (0: all in the step that needs it)")
          .range(0, 1e15)
          .add("merge_in_background", &C::merge_in_background, "",
               "Do that merge on a thread of its own, its result taken at the step the last slice would have been "
               "done in (the same answer either way)")
          .add("composed_map_max_walls", &C::composed_map_max_walls, "walls",
               "Compose adjacent local maps into one while they hold this many walls' points together, so that "
               "a merge takes in many (0: never)")
          .range(0, 1e5)
          .add("composition_work_max", &C::composition_work_max, "multiply-adds",
               "A composition is done in one step: only while it costs at most this (0: no bound)")
          .range(0, 1e15)
          .add("composition_cost_weight", &C::composition_cost_weight, "",
               "... and while this many times its multiply-adds are at most those of the merge it saves "
               "(0: whenever it fits)")
          .range(0, 1e6)
          .add("global_update_period", &C::global_update_period, "s",
               "Also do a global update this often (0: never on a timer)")
          .range(0, 1e6);
  return table;
}

class CekfNode : public filters::SlamNode {
 public:
  static core::PluginSpec spec() {
    core::PluginSpec s("cekf", core::PluginKind::Filter,
                       "Wall and landmark SLAM with the compressed EKF: a visible map updated at constant cost, "
                       "older maps as a chain of local maps, single-feature move-up, global updates on demand");
    filters::add_slam_node_interface(s);
    cekf_params().declare(s);
    return s;
  }

  explicit CekfNode(core::NodeContext& ctx) : CekfNode(ctx, cekf_params().read(ctx.params())) {}

 private:
  CekfNode(core::NodeContext& ctx, const CekfNodeOptions& o)
      : SlamNode(ctx, [o] { return std::make_unique<CekfBackend>(o.backend()); }),
        period_us_(static_cast<int64_t>(o.global_update_period * 1e6)) {}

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
    m.count("merges", b.merges());
    m.count("merging_steps", b.merging_steps());
    m.count("compositions", b.compositions());
  }

  int64_t period_us_ = 0, last_global_ = -1;
};

}  // namespace wallslam::filters

WALLSLAM_PLUGIN(wallslam::filters::CekfNode)
