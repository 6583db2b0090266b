// map_writer: the filter's last map as map.json, map.png and map.svg (see
// README.md).

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include <Eigen/Geometry>

#include "map_drawing.hpp"
#include "wallslam/eval/map_report.hpp"
#include "wallslam/geometry/stamped_pose2.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/io/json_text.hpp"
#include "wallslam/registry.hpp"
#include "world_survey.hpp"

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
    s.param("title", "Wall map", "", "Title of the pictures (their subtitle names the run)");
    s.param("eval_file", "map_eval.json", "",
            "With `world` and `ground_truth`: the map against the survey, as `wallslam eval --map` (empty: none)");
    s.path("world", "", "World file whose survey walls to draw (optional)");
    s.choice("align", "none", {"none", "first"},
             "first: move the map and path so that the first pose is the ground truth's at that time");
    s.param("covariance", false, "", "Draw 2-sigma ellipses of the map points");
    s.param("px_per_m", 4.0, "px/m", "Scale of the PNG and SVG").range(0.1, 100);
    s.param("scan_every", 2, "scans", "With `scan` wired: draw the points of every n-th scan at its estimated pose").range(1, 1e6);
    s.subscribes_port<msgs::map_t>("map", "The filter's map (the last one received is written)");
    s.subscribes_port<msgs::pose_t>("pose", "Estimated poses", false);
    s.subscribes_port<msgs::pose_corrections_t>("corrections",
                                                "Poses re-estimated (a repair, the smoothing at the end of a run): "
                                                "they replace those of the same times",
                                    false);
    s.subscribes_port<msgs::ground_truth_t>("ground_truth", "True poses", false);
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans, drawn as points under the map", false);
    return s;
  }

  explicit MapWriter(NodeContext& ctx) : ctx_(ctx) {
    ctx.subscribe<msgs::map_t>("map", [this](const msgs::map_t& m) { last_ = m; });
    ctx.subscribe<msgs::pose_t>("pose", [this](const msgs::pose_t& m) {
      path_.push_back({m.utime, Pose2{m.x, m.y, m.theta}});
    });
    ctx.subscribe<msgs::pose_corrections_t>("corrections", [this](const msgs::pose_corrections_t& c) {
      for (const msgs::pose_t& m : c.poses) correct(m);
    });
    ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& m) {
      truth_.push_back({m.utime, Pose2{m.x, m.y, m.yaw}});
    });
    const int every = static_cast<int>(ctx.params().get_int("scan_every"));
    ctx.subscribe<msgs::laser_scan_t>("scan", [this, every](const msgs::laser_scan_t& m) {
      if (scans_seen_++ % every == 0) scans_[m.utime] = scan_points(m);
    });
  }

  // The path is in time order; a correction replaces the pose of its time.
  void correct(const msgs::pose_t& m) {
    auto it = std::lower_bound(path_.begin(), path_.end(), m.utime,
                               [](const Stamped& s, int64_t t) { return s.utime < t; });
    if (it != path_.end() && it->utime == m.utime) it->pose = Pose2{m.x, m.y, m.theta};
  }

  void finish() override {
    if (!last_) {
      ctx_.metrics().fault("no_map", "no map message arrived; nothing written");
      return;
    }
    const Params& p = ctx_.params();
    const map::MapFile as_written = map::map_from_message(*last_);
    MapScene scene;
    scene.title = p.get_string("title");
    scene.subtitle = ctx_.run_label();
    scene.covariance = p.get_bool("covariance");
    scene.px_per_m = p.get_double("px_per_m");
    const Pose2 t = p.get_string("align") == "first" ? geometry::first_pose_alignment(path_, truth_) : Pose2{};
    scene.map = eval::moved_map(as_written, t);
    for (const auto& s : path_) {
      scene.path.push_back(t.transform(s.pose.position()));
      auto scan = scans_.find(s.utime);
      if (scan == scans_.end()) continue;
      const Pose2 at = t.compose(s.pose);
      for (const auto& q : scan->second) scene.scan_points.push_back(at.transform(q));
    }
    scene.truth = geometry::positions(truth_);
    if (!p.get_string("world").empty()) {
      const world::World world = world::load_world(p.get_string("world"));
      for (const auto& w : world.survey_walls()) scene.survey.push_back({w.a, w.b});
      if (!truth_.empty()) write_evaluation(as_written, world);
    }
    write_text(p.get_string("json_file"), map::map_to_json(scene.map));
    write(p.get_string("png_file"), [&](const std::string& f) { return write_map_png(scene, f); });
    write(p.get_string("svg_file"), [&](const std::string& f) { return write_map_svg(scene, f); });
    ctx_.metrics().count("map_walls", static_cast<int64_t>(scene.map.walls.size()));
    ctx_.metrics().count("map_points", static_cast<int64_t>(scene.map.points.size()));
  }

 private:
  using Stamped = geometry::StampedPose2;

  // The points of a scan in the robot frame (planar, valid ranges only).
  static std::vector<Eigen::Vector2d> scan_points(const msgs::laser_scan_t& m) {
    std::vector<Eigen::Vector2d> out;
    const Pose2 mount{m.sensor_pose[0], m.sensor_pose[1], m.sensor_pose[3]};
    for (int i = 0; i < m.nranges; ++i) {
      const double r = m.ranges[static_cast<std::size_t>(i)];
      if (!std::isfinite(r) || r <= m.range_min || r >= m.range_max) continue;
      const double a = m.angle_min + i * static_cast<double>(m.angle_increment);
      out.push_back(mount.transform({r * std::cos(a), r * std::sin(a)}));
    }
    return out;
  }

  // The map (in its own frame) against the survey, seen from the true path.
  void write_evaluation(const map::MapFile& map, const world::World& world) const {
    const auto report = eval::survey_report(map, world::survey_scene(world, eval::tum_poses(truth_)),
                                            eval::trajectory_alignment(path_, truth_));
    write_text(ctx_.params().get_string("eval_file"), io::json_text(report) + "\n");
  }

  // Files in the output folder, written atomically; an empty name: none.
  template <class Writer>
  void write(const std::string& name, Writer&& writer) const {
    if (!name.empty()) io::write_atomic(ctx_.output_dir() / name, writer);
  }
  void write_text(const std::string& name, const std::string& content) const {
    if (!name.empty()) io::write_file_atomic(ctx_.output_dir() / name, content);
  }

  NodeContext& ctx_;
  std::optional<msgs::map_t> last_;
  std::vector<Stamped> path_, truth_;
  std::map<int64_t, std::vector<Eigen::Vector2d>> scans_;  // by scan time, robot frame
  int64_t scans_seen_ = 0;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::MapWriter)
