#include "world_render.hpp"

#include <algorithm>
#include <cmath>

#include "wallslam/io/atomic_file.hpp"
#include "wallslam/canvas/canvas.hpp"

namespace wallslam::sim {

namespace {

// Hill shading: light from the north-west, plus a faint height tint.
void shade_terrain(canvas::Canvas& canvas, const World& world, const Terrain& terrain) {
  cv::Mat& img = canvas.image();
  const double s = canvas.scale();
  const cv::Point origin = canvas.px(world.bounds.xmin, world.bounds.ymax);
  const Eigen::Vector3d light = Eigen::Vector3d(-1, 1, 1.5).normalized();
  double hmin = 1e300, hmax = -1e300;
  for (double y = world.bounds.ymin; y <= world.bounds.ymax; y += 2)
    for (double x = world.bounds.xmin; x <= world.bounds.xmax; x += 2) {
      hmin = std::min(hmin, terrain.height(x, y));
      hmax = std::max(hmax, terrain.height(x, y));
    }
  const double span = std::max(1e-6, hmax - hmin);
  const int w = static_cast<int>((world.bounds.xmax - world.bounds.xmin) * s);
  const int h = static_cast<int>((world.bounds.ymax - world.bounds.ymin) * s);
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      const double x = world.bounds.xmin + (px + 0.5) / s, y = world.bounds.ymax - (py + 0.5) / s;
      const Eigen::Vector2d g = terrain.gradient(x, y);
      const Eigen::Vector3d n = Eigen::Vector3d(-g.x(), -g.y(), 1).normalized();
      const double lit = std::clamp(0.55 + 0.45 * n.dot(light) / light.z() * 0.8, 0.0, 1.0);
      const double tint = (terrain.height(x, y) - hmin) / span;
      const int r = origin.y + py, c = origin.x + px;
      if (r < 0 || c < 0 || r >= img.rows || c >= img.cols) continue;
      // Sand to olive with height.
      const double base_b = 170 - 60 * tint, base_g = 200 - 20 * tint, base_r = 215 - 40 * tint;
      img.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>(base_b * lit), static_cast<uchar>(base_g * lit),
                                           static_cast<uchar>(base_r * lit));
    }
}

}  // namespace

void render_world(const World& world, const Terrain& terrain, const std::vector<Vec2>& route,
                  const std::filesystem::path& png, double px_per_m) {
  canvas::Canvas canvas(world.bounds.xmin, world.bounds.ymin, world.bounds.xmax, world.bounds.ymax, px_per_m);
  shade_terrain(canvas, world, terrain);
  for (const auto& p : world.no_go) {
    canvas.fill(p.region, {120, 200, 120});
    canvas.polyline(p.region, {40, 120, 40}, 1, true);
  }
  for (const auto& p : world.surfaces) canvas.polyline(p.region, {80, 140, 200}, 1, true);
  for (const auto& p : world.plants) canvas.dot(p.center, p.radius, {60, 140, 60});
  for (const auto& b : world.boxes) {
    const cv::Scalar color = b.kind == "car" || b.kind == "vehicle" ? cv::Scalar(180, 110, 60) : cv::Scalar(90, 90, 140);
    canvas.fill(b.outline(), color);
  }
  for (const auto& m : world.movers) {
    std::vector<Vec2> path;
    for (const auto& k : m.path) path.emplace_back(k.pose.x, k.pose.y);
    if (path.size() > 1) canvas.polyline(path, {160, 60, 160}, 1);
    canvas.polyline(m.box_at(m.path.front().t).outline(), {160, 60, 160}, 2, true);
  }
  for (const auto& f : world.fences)
    for (std::size_t i = 1; i < f.points.size(); ++i) canvas.dashed(f.points[i - 1], f.points[i], {30, 30, 30}, 2, 0.8);
  for (const auto& b : world.buildings) {
    canvas.fill(b.footprint, {110, 110, 110});
    canvas.polyline(b.footprint, {20, 20, 20}, 2, true);
  }
  if (route.size() > 1) canvas.polyline(route, {30, 30, 220}, 2);
  canvas.dot({world.start.x, world.start.y}, 1.0, {0, 0, 200}, 4);
  canvas.text(world.name + " (" + std::to_string(world.buildings.size()) + " buildings)", {10, 25});
  canvas.scale_bar();
  core::io::write_atomic(png, [&](const std::string& f) { return canvas.write(f); });
}

}  // namespace wallslam::sim
