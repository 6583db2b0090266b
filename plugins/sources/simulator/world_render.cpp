#include "world_render.hpp"

#include <algorithm>
#include <cmath>

#include "wallslam/io/atomic_file.hpp"
#include "wallslam/canvas/figure.hpp"

namespace wallslam::sim {

namespace {

// Hill shading (light from the north-west) with a faint height tint,
// at `s` pixels per metre.
cv::Mat shaded_terrain(const World& world, const Terrain& terrain, double s) {
  const Eigen::Vector3d light = Eigen::Vector3d(-1, 1, 1.5).normalized();
  double hmin = 1e300, hmax = -1e300;
  for (double y = world.bounds.ymin; y <= world.bounds.ymax; y += 2)
    for (double x = world.bounds.xmin; x <= world.bounds.xmax; x += 2) {
      hmin = std::min(hmin, terrain.height(x, y));
      hmax = std::max(hmax, terrain.height(x, y));
    }
  const double span = std::max(1e-6, hmax - hmin);
  const int w = std::max(1, static_cast<int>((world.bounds.xmax - world.bounds.xmin) * s));
  const int h = std::max(1, static_cast<int>((world.bounds.ymax - world.bounds.ymin) * s));
  cv::Mat img(h, w, CV_8UC3);
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      const double x = world.bounds.xmin + (px + 0.5) / s, y = world.bounds.ymax - (py + 0.5) / s;
      const Eigen::Vector2d g = terrain.gradient(x, y);
      const Eigen::Vector3d n = Eigen::Vector3d(-g.x(), -g.y(), 1).normalized();
      const double lit = std::clamp(0.55 + 0.45 * n.dot(light) / light.z() * 0.8, 0.0, 1.0);
      const double tint = (terrain.height(x, y) - hmin) / span;
      // Sand to olive with height.
      const double base_b = 170 - 60 * tint, base_g = 200 - 20 * tint, base_r = 215 - 40 * tint;
      img.at<cv::Vec3b>(py, px) = cv::Vec3b(static_cast<uchar>(base_b * lit), static_cast<uchar>(base_g * lit),
                                             static_cast<uchar>(base_r * lit));
    }
  return img;
}

}  // namespace

void render_world(const World& world, const Terrain& terrain, const std::vector<Vec2>& route,
                  const std::filesystem::path& png, double px_per_m) {
  namespace st = canvas::style;
  canvas::Figure f("World " + world.name + ": " + std::to_string(world.buildings.size()) + " buildings",
                   "terrain hill-shaded, light from the north-west");
  f.set_scale(px_per_m);
  f.set_extent(world.bounds.xmin, world.bounds.ymin, world.bounds.xmax, world.bounds.ymax);
  f.raster(shaded_terrain(world, terrain, f.layout().scale), world.bounds.xmin, world.bounds.ymin, world.bounds.xmax,
           world.bounds.ymax);
  for (const auto& p : world.no_go) f.polygon(p.region, {120, 200, 120}, canvas::Stroke{{40, 120, 40}, 1}, "no-go area");
  for (const auto& p : world.surfaces) f.polyline(p.region, {{200, 140, 80}, 1}, "surface", true);
  for (const auto& p : world.plants) f.marks({p.center}, {{60, 140, 60}, p.radius, 1, false}, "plant");
  for (const auto& b : world.boxes) {
    const bool vehicle = b.kind == "car" || b.kind == "vehicle";
    f.polygon(b.outline(), vehicle ? canvas::Colour{60, 110, 180} : canvas::Colour{140, 90, 90}, std::nullopt,
              vehicle ? "parked vehicle" : "clutter");
  }
  for (const auto& m : world.movers) {
    std::vector<Vec2> path;
    for (const auto& k : m.path) path.emplace_back(k.pose.x, k.pose.y);
    f.polyline(path, {st::kPurple, 1, canvas::Dash::Dashed}, "moving object's path");
    f.polyline(m.box_at(m.path.front().t).outline(), {st::kPurple, 2}, "moving object", true);
  }
  for (const auto& fence : world.fences) f.polyline(fence.points, {{30, 30, 30}, 2, canvas::Dash::Dotted}, "fence");
  for (const auto& b : world.buildings)
    f.polygon(b.footprint, {110, 110, 110}, canvas::Stroke{{20, 20, 20}, 2}, "building");
  f.polyline(route, {st::kVermillion, 2}, "route");
  f.marks({{world.start.x, world.start.y}}, {st::kVermillion, 1.0, 5, false}, "start");
  core::io::write_atomic(png, [&](const std::string& file) { return f.write_png(file); });
}

}  // namespace wallslam::sim
