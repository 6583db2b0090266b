#include "choice_view.hpp"

#include <cmath>
#include <deque>

namespace wallslam::explore {

std::vector<uint8_t> open_unknown(const OccupancyGrid& g) {
  std::vector<uint8_t> out(static_cast<std::size_t>(g.nx()) * static_cast<std::size_t>(g.ny()), 0);
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  std::deque<Eigen::Vector2i> todo;
  const auto reach = [&](int x, int y) {
    if (!g.inside(x, y) || g.seen(x, y)) return;
    uint8_t& o = out[static_cast<std::size_t>(g.index(x, y))];
    if (o) return;
    o = 1;
    todo.emplace_back(x, y);
  };
  for (int y = 0; y < g.ny(); ++y)
    for (int x = 0; x < g.nx(); ++x)
      if (g.seen_open(x, y))
        for (int k = 0; k < 4; ++k) reach(x + dx[k], y + dy[k]);
  while (!todo.empty()) {
    const Eigen::Vector2i c = todo.front();
    todo.pop_front();
    for (int k = 0; k < 4; ++k) reach(c.x() + dx[k], c.y() + dy[k]);
  }
  return out;
}

ChoiceView choice_view(const OccupancyGrid& grid, const std::vector<uint8_t>& open, const Region& region,
                       const Vec2& from, const Choice& c, double radius) {
  const double step = grid.resolution();
  ChoiceView view;
  const auto count = [&](const Vec2& p) {
    if (!region.contains(p)) return;
    ++view.cells;
    const Eigen::Vector2i k = grid.cell(p);
    if (!grid.inside(k.x(), k.y())) return;
    if (open[static_cast<std::size_t>(grid.index(k.x(), k.y()))]) ++view.unknown;
    if (grid.seen_only_from_afar(k.x(), k.y())) ++view.far_obstacles;
  };
  const Vec2 u(std::cos(c.bearing), std::sin(c.bearing)), across(-u.y(), u.x());
  for (double d = step; d <= c.length; d += step)
    for (double side : {-1.5, 0.0, 1.5}) count(from + d * u + side * across);
  for (double dy = -radius; dy <= radius; dy += step)
    for (double dx = -radius; dx <= radius; dx += step)
      if (dx * dx + dy * dy <= radius * radius) count(c.end + Vec2(dx, dy));
  return view;
}

}  // namespace wallslam::explore
