// trajectory_plot: up to four estimated paths and the ground truth in one
// picture (see README.md).

#include <algorithm>
#include <array>
#include <memory>

#include "wallslam/geometry/stamped_pose2.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/canvas/figure.hpp"
#include "wallslam/registry.hpp"
#include "world.hpp"

namespace wallslam::sinks {

using namespace core;
using geometry::Pose2;

class TrajectoryPlot : public Node {
 public:
  static constexpr int kPaths = 4;
  static PluginSpec spec() {
    PluginSpec s("trajectory_plot", PluginKind::Sink,
                 "Draws up to four estimated paths over the ground truth (and the world's walls) into a PNG");
    s.param("file", "trajectories.png", "", "Picture to write (output folder)");
    s.param("title", "Trajectories", "", "Title of the picture (its subtitle names the run)");
    s.param("labels", std::vector<std::string>{"a", "b", "c", "d"}, "", "Legend of pose_a .. pose_d");
    s.path("world", "", "World file whose buildings to draw (optional)");
    s.choice("align", "first", {"none", "first"},
             "first: move each path so that its first pose is the ground truth's at that time");
    s.param("px_per_m", 4.0, "px/m", "Scale").range(0.1, 100);
    s.subscribes_port<msgs::ground_truth_t>("ground_truth", "True poses", false);
    for (const char* p : {"pose_a", "pose_b", "pose_c", "pose_d"})
      s.subscribes_port<msgs::pose_t>(p, "An estimated path", false);
    return s;
  }

  explicit TrajectoryPlot(NodeContext& ctx) : ctx_(ctx) {
    const char* ports[kPaths] = {"pose_a", "pose_b", "pose_c", "pose_d"};
    for (int i = 0; i < kPaths; ++i)
      ctx.subscribe<msgs::pose_t>(ports[i], [this, i](const msgs::pose_t& m) {
        paths_[i].push_back({m.utime, {m.x, m.y, m.theta}});
      });
    ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& m) {
      truth_.push_back({m.utime, {m.x, m.y, m.yaw}});
    });
  }

  void finish() override {
    const Params& p = ctx_.params();
    std::unique_ptr<world::World> world;
    if (!p.get_string("world").empty()) world = std::make_unique<world::World>(world::load_world(p.get_string("world")));
    if (p.get_string("align") == "first")
      for (auto& path : paths_) align_first(path);
    if (truth_.empty() && std::all_of(paths_.begin(), paths_.end(), [](const auto& v) { return v.empty(); }))
      return;  // nothing to draw
    namespace st = canvas::style;
    canvas::Figure f(p.get_string("title"), ctx_.run_label());
    f.set_scale(p.get_double("px_per_m"));
    if (world)
      for (const auto& b : world->buildings) f.polygon(b.footprint, st::kLightGrey, std::nullopt, "buildings");
    f.polyline(geometry::positions(truth_), st::truth(), "ground truth");
    // Paths that run on top of each other stay apart by width and dash: a
    // broad pale one under a thin dark one, then dashed, then dotted.
    const canvas::Stroke strokes[kPaths] = {{st::kSky, 4, canvas::Dash::Solid},
                                            {st::kVermillion, 1.5, canvas::Dash::Solid},
                                            {st::kBlue, 2, canvas::Dash::Dashed},
                                            {st::kPurple, 2.5, canvas::Dash::Dotted}};
    const auto& labels = p.get_strings("labels");
    for (int i = 0; i < kPaths; ++i)
      f.polyline(geometry::positions(paths_[i]), strokes[i], i < int(labels.size()) ? labels[i] : "path");
    io::write_atomic(ctx_.output_dir() / p.get_string("file"), [&](const std::string& file) { return f.write_png(file); });
  }

 private:
  using Stamped = geometry::StampedPose2;

  void align_first(std::vector<Stamped>& path) const {
    const Pose2 t = geometry::first_pose_alignment(path, truth_);
    for (auto& s : path) s.pose = t.compose(s.pose);
  }

  NodeContext& ctx_;
  std::array<std::vector<Stamped>, kPaths> paths_;
  std::vector<Stamped> truth_;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::TrajectoryPlot)
