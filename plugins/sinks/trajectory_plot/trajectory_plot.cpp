// trajectory_plot: up to four estimated paths and the ground truth in one
// picture (see README.md).

#include <array>
#include <memory>

#include "wallslam/geometry/stamped_pose2.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/canvas/canvas.hpp"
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
    double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
    auto grow = [&](double x, double y) {
      xmin = std::min(xmin, x);
      ymin = std::min(ymin, y);
      xmax = std::max(xmax, x);
      ymax = std::max(ymax, y);
    };
    for (const auto& path : paths_)
      for (const auto& s : path) grow(s.pose.x, s.pose.y);
    for (const auto& s : truth_) grow(s.pose.x, s.pose.y);
    if (world) {
      grow(world->bounds.xmin, world->bounds.ymin);
      grow(world->bounds.xmax, world->bounds.ymax);
    }
    if (xmin > xmax) return;  // nothing to draw
    canvas::Canvas canvas(xmin - 5, ymin - 5, xmax + 5, ymax + 5, p.get_double("px_per_m"), 60);
    if (world)
      for (const auto& b : world->buildings) canvas.polyline(b.footprint, {150, 150, 150}, 2, true);
    draw(canvas, truth_, {0, 0, 0}, 2);
    const cv::Scalar colors[kPaths] = {{40, 160, 40}, {40, 40, 220}, {220, 120, 20}, {180, 40, 180}};
    const auto& labels = p.get_strings("labels");
    int legend = 0;
    auto legend_line = [&](const std::string& text, cv::Scalar color) {
      const int y = 20 + 20 * legend++;
      cv::line(canvas.image(), {10, y - 5}, {40, y - 5}, color, 3);
      canvas.text(text, {48, y});
    };
    if (!truth_.empty()) legend_line("ground truth", {0, 0, 0});
    for (int i = 0; i < kPaths; ++i) {
      if (paths_[i].empty()) continue;
      draw(canvas, paths_[i], colors[i], 2);
      legend_line(i < int(labels.size()) ? labels[i] : "path", colors[i]);
    }
    canvas.scale_bar();
    io::write_atomic(ctx_.output_dir() / p.get_string("file"), [&](const std::string& f) { return canvas.write(f); });
  }

 private:
  using Stamped = geometry::StampedPose2;

  void align_first(std::vector<Stamped>& path) const {
    const Pose2 t = geometry::first_pose_alignment(path, truth_);
    for (auto& s : path) s.pose = t.compose(s.pose);
  }

  static void draw(canvas::Canvas& canvas, const std::vector<Stamped>& path, cv::Scalar color, int thickness) {
    const std::vector<Eigen::Vector2d> pts = geometry::positions(path);
    if (pts.size() > 1) canvas.polyline(pts, color, thickness);
  }

  NodeContext& ctx_;
  std::array<std::vector<Stamped>, kPaths> paths_;
  std::vector<Stamped> truth_;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::TrajectoryPlot)
