// map_writer: the filter's last map as map.json, map.png and map.svg (see
// README.md).

#include <memory>
#include <optional>

#include <Eigen/Geometry>

#include "map_drawing.hpp"
#include "wallslam/geometry/pose2.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/registry.hpp"
#include "world.hpp"

namespace wallslam::sinks {

using namespace core;
using geometry::Pose2;

class MapWriter : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("map_writer", PluginKind::Sink,
                 "Writes the last map as map.json (points with covariance, walls as index pairs) and draws it "
                 "with the path, survey walls and true path into map.png and map.svg");
    s.param("json_file", "map.json", "", "Map file (output folder; empty: none)");
    s.param("png_file", "map.png", "", "Picture (empty: none)");
    s.param("svg_file", "map.svg", "", "Vector picture (empty: none)");
    s.path("world", "", "World file whose survey walls to draw (optional)");
    s.choice("align", "none", {"none", "first"},
             "first: move the map and path so that the first pose is the ground truth's at that time");
    s.param("covariance", false, "", "Draw 2-sigma ellipses of the map points");
    s.param("px_per_m", 4.0, "px/m", "Scale of the PNG and SVG").range(0.1, 100);
    s.subscribes_port<msgs::map_t>("map", "The filter's map (the last one received is written)");
    s.subscribes_port<msgs::pose_t>("pose", "Estimated poses", false);
    s.subscribes_port<msgs::ground_truth_t>("ground_truth", "True poses", false);
    return s;
  }

  explicit MapWriter(NodeContext& ctx) : ctx_(ctx) {
    ctx.subscribe<msgs::map_t>("map", [this](const msgs::map_t& m) { last_ = m; });
    ctx.subscribe<msgs::pose_t>("pose", [this](const msgs::pose_t& m) {
      path_.push_back({m.utime, Pose2{m.x, m.y, m.theta}});
    });
    ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& m) {
      truth_.push_back({m.utime, Pose2{m.x, m.y, m.yaw}});
    });
  }

  void finish() override {
    if (!last_) {
      ctx_.metrics().fault("no_map", "no map message arrived; nothing written");
      return;
    }
    const Params& p = ctx_.params();
    MapScene scene;
    scene.map = map::map_from_message(*last_);
    scene.covariance = p.get_bool("covariance");
    scene.px_per_m = p.get_double("px_per_m");
    const Pose2 t = p.get_string("align") == "first" ? first_alignment() : Pose2{};
    for (auto& q : scene.map.points) {
      q.xy = t.transform(q.xy);
      const Eigen::Matrix2d r = Eigen::Rotation2Dd(t.theta).toRotationMatrix();
      q.cov = r * q.cov * r.transpose();
    }
    for (const auto& s : path_) scene.path.push_back(t.transform(s.pose.position()));
    for (const auto& s : truth_) scene.truth.push_back(s.pose.position());
    if (!p.get_string("world").empty())
      for (const auto& w : sim::load_world(p.get_string("world")).survey_walls()) scene.survey.push_back({w.a, w.b});
    write(p.get_string("json_file"), [&](const std::string& f) { io::write_file_atomic(f, map::map_to_json(scene.map)); });
    write(p.get_string("png_file"), [&](const std::string& f) { write_map_png(scene, f); });
    write(p.get_string("svg_file"), [&](const std::string& f) { write_map_svg(scene, f); });
    ctx_.metrics().count("map_walls", static_cast<int64_t>(scene.map.walls.size()));
    ctx_.metrics().count("map_points", static_cast<int64_t>(scene.map.points.size()));
  }

 private:
  struct Stamped {
    int64_t utime;
    Pose2 pose;
  };

  template <class Writer>
  void write(const std::string& name, Writer&& writer) const {
    if (name.empty()) return;
    io::AtomicOutput out(ctx_.output_dir() / name);
    writer(out.temp_path().string());
    out.commit();
  }

  Pose2 first_alignment() const {
    if (path_.empty() || truth_.empty()) return {};
    const Stamped* best = &truth_.front();
    for (const auto& s : truth_)
      if (std::llabs(s.utime - path_.front().utime) < std::llabs(best->utime - path_.front().utime)) best = &s;
    return best->pose.compose(path_.front().pose.inverse());
  }

  NodeContext& ctx_;
  std::optional<msgs::map_t> last_;
  std::vector<Stamped> path_, truth_;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::MapWriter)
