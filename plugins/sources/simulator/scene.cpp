#include "scene.hpp"

#include <algorithm>
#include <cmath>

#include "grid_walk.hpp"

namespace wallslam::sim {

namespace {
constexpr double kCell = 2.0;  // m
}

Scene::Scene(const World& world, const Terrain& terrain) : world_(world), terrain_(terrain) {
  constexpr double kMargin = 10;
  x0_ = world.bounds.xmin - kMargin;
  y0_ = world.bounds.ymin - kMargin;
  cell_ = kCell;
  nx_ = static_cast<int>(std::ceil((world.bounds.xmax - world.bounds.xmin + 2 * kMargin) / cell_));
  ny_ = static_cast<int>(std::ceil((world.bounds.ymax - world.bounds.ymin + 2 * kMargin) / cell_));
  cells_.resize(static_cast<std::size_t>(nx_) * ny_);

  for (const auto& b : world.buildings) {
    // A building stands on a level foundation at its lowest corner.
    double base = 1e300;
    for (const auto& p : b.footprint) base = std::min(base, terrain.height(p.x(), p.y()));
    for (const auto& e : geometry::polygon_edges(b.footprint))
      add({HitKind::Wall, e, {0, 0}, 0, false, base + b.height, false, 0.0});
  }
  for (const auto& f : world.fences)
    for (std::size_t i = 1; i < f.points.size(); ++i)
      add({HitKind::Fence, {f.points[i - 1], f.points[i]}, {0, 0}, 0, false, f.height, true, f.see_through});
  for (const auto& b : world.boxes)
    for (const auto& e : geometry::polygon_edges(b.outline()))
      add({HitKind::Box, e, {0, 0}, 0, false, b.height, true, 0.0});
  for (const auto& p : world.plants)
    add({HitKind::Plant, {}, p.center, p.radius, true, p.height, true, p.see_through});
  mailbox_.assign(obstacles_.size(), 0);
}

void Scene::add(const Obstacle& o) {
  const int id = static_cast<int>(obstacles_.size());
  obstacles_.push_back(o);
  double xmin, xmax, ymin, ymax;
  if (o.circle) {
    xmin = o.center.x() - o.radius;
    xmax = o.center.x() + o.radius;
    ymin = o.center.y() - o.radius;
    ymax = o.center.y() + o.radius;
  } else {
    xmin = std::min(o.seg.a.x(), o.seg.b.x());
    xmax = std::max(o.seg.a.x(), o.seg.b.x());
    ymin = std::min(o.seg.a.y(), o.seg.b.y());
    ymax = std::max(o.seg.a.y(), o.seg.b.y());
  }
  const int cx0 = std::clamp(static_cast<int>(std::floor((xmin - x0_) / cell_)), 0, nx_ - 1);
  const int cx1 = std::clamp(static_cast<int>(std::floor((xmax - x0_) / cell_)), 0, nx_ - 1);
  const int cy0 = std::clamp(static_cast<int>(std::floor((ymin - y0_) / cell_)), 0, ny_ - 1);
  const int cy1 = std::clamp(static_cast<int>(std::floor((ymax - y0_) / cell_)), 0, ny_ - 1);
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx) {
      if (!o.circle) {
        // Only cells the segment actually crosses (inflated by a hair).
        const Vec2 lo(x0_ + cx * cell_ - 1e-6, y0_ + cy * cell_ - 1e-6);
        const Vec2 hi(lo.x() + cell_ + 2e-6, lo.y() + cell_ + 2e-6);
        const Polygon box = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
        bool touches = geometry::point_in_polygon(o.seg.a, box) || geometry::point_in_polygon(o.seg.b, box);
        for (const auto& e : geometry::polygon_edges(box)) touches = touches || geometry::segments_intersect(e, o.seg);
        if (!touches) continue;
      }
      cells_[cell_index(cx, cy)].push_back(id);
    }
}

std::optional<double> Scene::hit_obstacle(const Obstacle& ob, const Vec2& o2, const Vec2& d2, double max_t,
                                          const Eigen::Vector3d& o, double dz_per_t, core::Rng& rng) const {
  const std::optional<double> t =
      ob.circle ? geometry::ray_circle(o2, d2, ob.center, ob.radius, max_t) : geometry::ray_segment(o2, d2, ob.seg, max_t);
  if (!t) return std::nullopt;
  const Vec2 p = o2 + *t * d2;
  const double z = o.z() + *t * dz_per_t;
  const double ground = terrain_.height(p.x(), p.y());
  const double top = ob.top_above_ground ? ground + ob.top : ob.top;
  if (z > top || z < ground - 0.05) return std::nullopt;
  if (ob.see_through > 0 && rng.bernoulli(ob.see_through)) return std::nullopt;
  return t;
}

RayHit Scene::cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range, double t,
                   core::Rng& rng) const {
  RayHit best{max_range, HitKind::None, -1};
  const double dxy = std::hypot(d.x(), d.y());
  if (auto g = terrain_.intersect(o, d, max_range)) best = {*g, HitKind::Ground, -1};
  if (dxy < 1e-9) return best;
  const Vec2 o2(o.x(), o.y()), d2(d.x() / dxy, d.y() / dxy);
  const double dz_per_t = d.z() / dxy;  // height change per metre of horizontal travel
  double max_t = best.range * dxy;      // horizontal distance still worth searching

  // Moving objects, checked every ray (there are few).
  for (const auto& m : world_.movers) {
    const Box box = m.box_at(t);
    for (const auto& e : geometry::polygon_edges(box.outline())) {
      Obstacle ob{HitKind::Mover, e, {0, 0}, 0, false, box.height, true, 0.0};
      if (auto h = hit_obstacle(ob, o2, d2, max_t, o, dz_per_t, rng)) {
        max_t = *h;
        best = {*h / dxy, HitKind::Mover, -1};
      }
    }
  }

  // Walk the grid (Amanatides & Woo) until a hit lies within the cell walked.
  ++ray_id_;
  GridWalk walk(o2.x(), o2.y(), d2.x(), d2.y(), x0_, y0_, cell_);
  double t_enter = 0;
  while (t_enter <= max_t && walk.cx >= 0 && walk.cy >= 0 && walk.cx < nx_ && walk.cy < ny_) {
    for (int id : cells_[cell_index(walk.cx, walk.cy)]) {
      if (mailbox_[id] == ray_id_) continue;
      mailbox_[id] = ray_id_;
      const Obstacle& ob = obstacles_[id];
      if (auto h = hit_obstacle(ob, o2, d2, max_t, o, dz_per_t, rng)) {
        max_t = *h;
        best = {*h / dxy, ob.kind, id};
      }
    }
    const double t_exit = walk.leave();
    if (max_t <= t_exit) break;
    t_enter = t_exit;
    walk.step();
  }
  return best;
}

bool Scene::collides(const Polygon& footprint, double t, double clearance) const {
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& p : footprint) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  const auto edges = geometry::polygon_edges(footprint);
  auto touches_segment = [&](const Segment& s) {
    if (geometry::point_in_polygon(s.a, footprint) || geometry::point_in_polygon(s.b, footprint)) return true;
    for (const auto& e : edges)
      if (geometry::segments_intersect(e, s)) return true;
    return false;
  };
  auto touches_circle = [&](const Vec2& c, double r) {
    return geometry::point_in_polygon(c, footprint) || geometry::distance_to_polygon(c, footprint) < r;
  };
  const int cx0 = std::clamp(static_cast<int>(std::floor((xmin - x0_) / cell_)), 0, nx_ - 1);
  const int cx1 = std::clamp(static_cast<int>(std::floor((xmax - x0_) / cell_)), 0, nx_ - 1);
  const int cy0 = std::clamp(static_cast<int>(std::floor((ymin - y0_) / cell_)), 0, ny_ - 1);
  const int cy1 = std::clamp(static_cast<int>(std::floor((ymax - y0_) / cell_)), 0, ny_ - 1);
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx)
      for (int id : cells_[cell_index(cx, cy)]) {
        const Obstacle& ob = obstacles_[id];
        const double height = ob.top_above_ground ? ob.top : 1e9;
        if (height < clearance) continue;
        if (ob.circle ? touches_circle(ob.center, ob.radius) : touches_segment(ob.seg)) return true;
      }
  for (const auto& m : world_.movers) {
    const Box box = m.box_at(t);
    for (const auto& e : geometry::polygon_edges(box.outline()))
      if (touches_segment(e)) return true;
  }
  return false;
}

}  // namespace wallslam::sim
