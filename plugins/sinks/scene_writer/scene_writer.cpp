// scene_writer: the map as a 3-D scene for MRPT's SceneViewer3D (see
// README.md).

#include <cmath>
#include <map>
#include <optional>

#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CPointCloud.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfTriangles.h>

#include "wallslam/geometry/pose2.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/map/map_file.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::sinks {

using namespace core;
using geometry::Pose2;
using mrpt::math::TPoint3Df;

class SceneWriter : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("scene_writer", PluginKind::Sink,
                 "Writes the last map as map.3Dscene for MRPT's SceneViewer3D: walls as vertical quads, the "
                 "estimated (and true) path, and laser points");
    s.param("file", "map.3Dscene", "", "Scene file (output folder)");
    s.param("wall_height", 3.0, "m", "Height the walls are drawn with").range(0.1, 50);
    s.param("scan_every", 5, "scans", "With `scan` wired: the points of every n-th scan at its estimated pose").range(1, 1e6);
    s.subscribes_port<msgs::map_t>("map", "The filter's map (the last one received is written)");
    s.subscribes_port<msgs::pose_t>("pose", "Estimated poses", false);
    s.subscribes_port<msgs::ground_truth_t>("ground_truth", "True poses", false);
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans, drawn as points", false);
    return s;
  }

  explicit SceneWriter(NodeContext& ctx) : ctx_(ctx) {
    ctx.subscribe<msgs::map_t>("map", [this](const msgs::map_t& m) { last_ = m; });
    ctx.subscribe<msgs::pose_t>("pose", [this](const msgs::pose_t& m) { on_pose(m); });
    ctx.subscribe<msgs::ground_truth_t>("ground_truth", [this](const msgs::ground_truth_t& m) {
      truth_.push_back({static_cast<float>(m.x), static_cast<float>(m.y), static_cast<float>(m.z)});
    });
    const int every = static_cast<int>(ctx.params().get_int("scan_every"));
    ctx.subscribe<msgs::laser_scan_t>("scan", [this, every](const msgs::laser_scan_t& m) {
      if (seen_++ % every == 0) scans_[m.utime] = m;
      while (scans_.size() > 50) scans_.erase(scans_.begin());
    });
  }

  void finish() override {
    if (!last_) {
      ctx_.metrics().fault("no_map", "no map message arrived; nothing written");
      return;
    }
    mrpt::opengl::COpenGLScene scene;
    scene.insert(walls(map::map_from_message(*last_)));
    scene.insert(line_strip(path_, {220, 40, 40}));
    if (!truth_.empty()) scene.insert(line_strip(truth_, {0, 0, 0}));
    if (!points_->empty()) scene.insert(points_);
    io::write_atomic(ctx_.output_dir() / ctx_.params().get_string("file"), [&](const std::string& f) {
      if (!scene.saveToFile(f)) throw std::runtime_error("cannot write the scene");
    });
    ctx_.metrics().count("scene_walls", static_cast<int64_t>(last_->walls.size()));
  }

 private:
  void on_pose(const msgs::pose_t& m) {
    path_.push_back({static_cast<float>(m.x), static_cast<float>(m.y), 0.05f});
    auto it = scans_.find(m.utime);
    if (it == scans_.end()) return;
    const auto& s = it->second;
    const Pose2 at = Pose2{m.x, m.y, m.theta}.compose(Pose2{s.sensor_pose[0], s.sensor_pose[1], s.sensor_pose[3]});
    for (int i = 0; i < s.nranges; ++i) {
      const double r = s.ranges[static_cast<std::size_t>(i)];
      if (!std::isfinite(r) || r <= s.range_min || r >= s.range_max) continue;
      const double a = s.angle_min + i * static_cast<double>(s.angle_increment);
      const auto p = at.transform({r * std::cos(a), r * std::sin(a)});
      points_->insertPoint(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(s.sensor_pose[2]));
    }
    scans_.erase(scans_.begin(), std::next(it));
  }

  mrpt::opengl::CSetOfTriangles::Ptr walls(const map::MapFile& map) const {
    auto tris = mrpt::opengl::CSetOfTriangles::Create();
    const float h = static_cast<float>(ctx_.params().get_double("wall_height"));
    for (const auto& w : map.walls) {
      const auto a = map.end(w, 0), b = map.end(w, 1);
      const TPoint3Df a0(a.x(), a.y(), 0), b0(b.x(), b.y(), 0), a1(a.x(), a.y(), h), b1(b.x(), b.y(), h);
      for (auto t : {mrpt::opengl::TTriangle(a0, b0, b1), mrpt::opengl::TTriangle(a0, b1, a1)}) {
        for (auto& v : t.vertices) v.setColor({150, 150, 160});
        tris->insertTriangle(t);
      }
    }
    return tris;
  }

  static mrpt::opengl::CSetOfLines::Ptr line_strip(const std::vector<TPoint3Df>& pts, mrpt::img::TColor color) {
    auto lines = mrpt::opengl::CSetOfLines::Create();
    for (std::size_t i = 1; i < pts.size(); ++i)
      lines->appendLine(pts[i - 1].x, pts[i - 1].y, pts[i - 1].z, pts[i].x, pts[i].y, pts[i].z);
    lines->setColor_u8(color);
    lines->setLineWidth(2);
    return lines;
  }

  NodeContext& ctx_;
  std::optional<msgs::map_t> last_;
  std::vector<TPoint3Df> path_, truth_;
  std::map<int64_t, msgs::laser_scan_t> scans_;
  mrpt::opengl::CPointCloud::Ptr points_ = mrpt::opengl::CPointCloud::Create();
  int64_t seen_ = 0;
};

}  // namespace wallslam::sinks

WALLSLAM_PLUGIN(wallslam::sinks::SceneWriter)
