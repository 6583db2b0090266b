#include "occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

namespace wallslam::explore {

OccupancyGrid::OccupancyGrid(const Region& area, GridOptions o) : o_(o), x0_(area.xmin), y0_(area.ymin) {
  nx_ = std::max(1, static_cast<int>(std::ceil((area.xmax - area.xmin) / o_.resolution)));
  ny_ = std::max(1, static_cast<int>(std::ceil((area.ymax - area.ymin) / o_.resolution)));
  logodds_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0.0f);
  hits_.assign(logodds_.size(), 0);
  driven_.assign(logodds_.size(), false);
  if (o_.seen_range > 0) {
    seen_.assign(logodds_.size(), false);
    far_hits_.assign(logodds_.size(), false);
  }
}

void OccupancyGrid::note_seen(const Beam& b) {
  const double len = (b.to - b.from).norm();
  const double reach = std::min(len, o_.seen_range);
  const int steps = std::max(1, static_cast<int>(std::ceil(reach / (0.5 * o_.resolution))));
  const Vec2 u = len > 0 ? Vec2((b.to - b.from) / len) : Vec2::Zero();
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2i c = cell(b.from + u * (reach * k / steps));
    if (inside(c.x(), c.y())) seen_[static_cast<std::size_t>(index(c.x(), c.y()))] = true;
  }
  if (b.hit && len > o_.free_range && len <= o_.seen_range) {
    const Eigen::Vector2i c = cell(b.to);
    if (inside(c.x(), c.y())) far_hits_[static_cast<std::size_t>(index(c.x(), c.y()))] = true;
  }
}

void OccupancyGrid::mark_driven(const Vec2& p) {
  const Eigen::Vector2i c = cell(p);
  if (inside(c.x(), c.y())) driven_[static_cast<std::size_t>(index(c.x(), c.y()))] = true;
}

Eigen::Vector2i OccupancyGrid::cell(const Vec2& p) const {
  return {static_cast<int>(std::floor((p.x() - x0_) / o_.resolution)),
          static_cast<int>(std::floor((p.y() - y0_) / o_.resolution))};
}

Vec2 OccupancyGrid::centre(int cx, int cy) const {
  return {x0_ + (cx + 0.5) * o_.resolution, y0_ + (cy + 0.5) * o_.resolution};
}

void OccupancyGrid::add(int cx, int cy, double delta, bool hit) {
  if (!inside(cx, cy)) return;
  const auto i = static_cast<std::size_t>(index(cx, cy));
  if (hit && hits_[i] < 255) ++hits_[i];
  float& l = logodds_[i];
  l = static_cast<float>(std::clamp(l + delta, -o_.clamp, o_.clamp));
}

void OccupancyGrid::insert(const std::vector<Beam>& beams) {
  for (const Beam& b : beams) {
    if (!seen_.empty()) note_seen(b);
    Vec2 to = b.to;
    bool hit = b.hit;
    const double len = (to - b.from).norm();
    if (len > o_.free_range) {
      to = b.from + (to - b.from) * (o_.free_range / len);
      hit = false;
    }
    // Walk the cells from `from` to `to` (sampled at a quarter cell), the
    // last one excluded when it is the hit.
    const Eigen::Vector2i end = cell(to);
    const int steps = std::max(1, static_cast<int>(std::ceil((to - b.from).norm() / (0.25 * o_.resolution))));
    Eigen::Vector2i last(-1 << 30, 0);
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2i c = cell(b.from + (to - b.from) * (static_cast<double>(k) / steps));
      if (c == last) continue;
      last = c;
      if (hit && c == end) break;
      add(c.x(), c.y(), o_.miss, false);
    }
    if (hit) add(end.x(), end.y(), o_.hit, true);
  }
}

OccupancyGrid::State OccupancyGrid::state(int cx, int cy) const {
  if (!inside(cx, cy)) return kUnknown;
  const auto i = static_cast<std::size_t>(index(cx, cy));
  const float l = logodds_[i];
  if (l >= o_.occupied_above || hits_[i] >= o_.sticky_hits) return kOccupied;
  if (l <= o_.free_below) return kFree;
  return kUnknown;
}

OccupancyGrid::State OccupancyGrid::state_at(const Vec2& p) const {
  const Eigen::Vector2i c = cell(p);
  return state(c.x(), c.y());
}

bool OccupancyGrid::line_clear(const Vec2& a, const Vec2& b, double clearance) const {
  const int r = static_cast<int>(std::ceil(clearance / o_.resolution));
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * o_.resolution))));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2i c = cell(a + (b - a) * (static_cast<double>(k) / steps));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if ((dx * dx + dy * dy) <= r * r && state(c.x() + dx, c.y() + dy) == kOccupied) return false;
  }
  return true;
}

}  // namespace wallslam::explore
