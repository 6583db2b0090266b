#include "frontiers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace wallslam::explore {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

std::vector<bool> FrontierSearch::blocked(const OccupancyGrid& g, double radius) const {
  std::vector<bool> out(static_cast<std::size_t>(g.nx()) * static_cast<std::size_t>(g.ny()), false);
  const int r = static_cast<int>(std::ceil(radius / g.resolution()));
  for (int y = 0; y < g.ny(); ++y)
    for (int x = 0; x < g.nx(); ++x) {
      if (g.state(x, y) != OccupancyGrid::kOccupied) continue;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
          if (g.inside(x + dx, y + dy) && (dx * dx + dy * dy) * g.resolution() * g.resolution() <= radius * radius)
            out[static_cast<std::size_t>(g.index(x + dx, y + dy))] = true;
    }
  return out;
}

void FrontierSearch::dijkstra(const OccupancyGrid& g, const Eigen::Vector2i& start, bool through_driven) {
  const std::size_t n = static_cast<std::size_t>(g.nx()) * static_cast<std::size_t>(g.ny());
  dist_.assign(n, kInf);
  previous_.assign(n, -1);
  if (!g.inside(start.x(), start.y())) return;
  const std::vector<bool> wall = blocked(g, o_.inflation);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist_[static_cast<std::size_t>(g.index(start.x(), start.y()))] = 0;
  open.push({0.0f, g.index(start.x(), start.y())});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist_[static_cast<std::size_t>(i)]) continue;
    const int x = i % g.nx(), y = i / g.nx();
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!g.inside(nx, ny)) continue;
      const int j = g.index(nx, ny);
      // Through free cells clear of obstacles only; but the robot may stand
      // close to a wall or on cells not yet seen, so near it those count.
      const bool near_robot = d < o_.inflation + 1.0;
      const bool driven = through_driven && g.driven(nx, ny);
      if (!near_robot && !driven && (g.state(nx, ny) != OccupancyGrid::kFree || wall[static_cast<std::size_t>(j)]))
        continue;
      if (near_robot && !driven && g.state(nx, ny) == OccupancyGrid::kOccupied) continue;
      const float step = static_cast<float>(g.resolution() * (k < 4 ? 1.0 : M_SQRT2));
      if (d + step < dist_[static_cast<std::size_t>(j)]) {
        dist_[static_cast<std::size_t>(j)] = d + step;
        previous_[static_cast<std::size_t>(j)] = i;
        open.push({d + step, j});
      }
    }
  }
}

std::vector<Frontier> FrontierSearch::search(const OccupancyGrid& g, const Vec2& robot, const Region& region,
                                             bool through_driven) {
  dijkstra(g, g.cell(robot), through_driven);
  const std::size_t n = dist_.size();
  // Free, next to unknown, and not next to an obstacle: the cells along a
  // wall whose far side is unknown are no way into the unknown.
  auto is_frontier = [&](int x, int y) {
    if (g.state(x, y) != OccupancyGrid::kFree || !region.contains(g.centre(x, y))) return false;
    bool unknown = false;
    for (int k = 0; k < 8; ++k) {
      const auto s = g.state(x + kDx[k], y + kDy[k]);
      if (s == OccupancyGrid::kOccupied) return false;
      unknown = unknown || (k < 4 && g.inside(x + kDx[k], y + kDy[k]) && s == OccupancyGrid::kUnknown);
    }
    return unknown;
  };
  std::vector<bool> seen(n, false);
  const std::vector<bool> near_wall = blocked(g, o_.goal_clearance);
  std::vector<Frontier> out;
  for (int y = 0; y < g.ny(); ++y)
    for (int x = 0; x < g.nx(); ++x) {
      if (seen[static_cast<std::size_t>(g.index(x, y))] || !is_frontier(x, y)) continue;
      // Grow one frontier (8-connected).
      Frontier f;
      std::vector<Eigen::Vector2i> stack{{x, y}};
      seen[static_cast<std::size_t>(g.index(x, y))] = true;
      while (!stack.empty()) {
        const Eigen::Vector2i c = stack.back();
        stack.pop_back();
        f.cells.push_back(c);
        for (int k = 0; k < 8; ++k) {
          const int cx = c.x() + kDx[k], cy = c.y() + kDy[k];
          if (!g.inside(cx, cy) || seen[static_cast<std::size_t>(g.index(cx, cy))] || !is_frontier(cx, cy)) continue;
          seen[static_cast<std::size_t>(g.index(cx, cy))] = true;
          stack.push_back({cx, cy});
        }
      }
      if (static_cast<int>(f.cells.size()) < o_.min_cells) continue;
      // The goal: its nearest cell with room for the robot to get there
      // (avoidance keeps it off walls, so a goal on one is never reached).
      f.distance = std::numeric_limits<double>::infinity();
      for (const auto& c : f.cells) {
        if (near_wall[static_cast<std::size_t>(g.index(c.x(), c.y()))]) continue;
        const float d = dist_[static_cast<std::size_t>(g.index(c.x(), c.y()))];
        if (d < f.distance) {
          f.distance = d;
          f.goal = c;
        }
      }
      if (!std::isfinite(f.distance)) continue;  // cannot be reached
      f.goal_xy = g.centre(f.goal.x(), f.goal.y());
      out.push_back(std::move(f));
    }
  std::stable_sort(out.begin(), out.end(), [](const Frontier& a, const Frontier& b) { return a.distance < b.distance; });
  return out;
}

double FrontierSearch::distance_to(const OccupancyGrid& g, const Eigen::Vector2i& goal) const {
  if (!g.inside(goal.x(), goal.y()) || dist_.empty()) return std::numeric_limits<double>::infinity();
  return dist_[static_cast<std::size_t>(g.index(goal.x(), goal.y()))];
}

std::vector<Vec2> FrontierSearch::path_to(const OccupancyGrid& g, const Eigen::Vector2i& goal) const {
  if (!std::isfinite(distance_to(g, goal))) return {};
  std::vector<Vec2> out;
  for (int i = g.index(goal.x(), goal.y()); i >= 0; i = previous_[static_cast<std::size_t>(i)])
    out.push_back(g.centre(i % g.nx(), i / g.nx()));
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace wallslam::explore
