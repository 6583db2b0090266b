#include "wall_grid.hpp"

#include <algorithm>
#include <cmath>

namespace wallslam::filters {

void WallGrid::remove(int wall) {
  auto it = where_.find(wall);
  if (it == where_.end()) return;
  for (Key k : it->second) {
    auto& v = cells_[k];
    v.erase(std::remove(v.begin(), v.end(), wall), v.end());
  }
  it->second.clear();
}

void WallGrid::place(int wall, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  remove(wall);
  auto& keys = where_[wall];
  const int x0 = static_cast<int>(std::floor(std::min(a.x(), b.x()) / cell_));
  const int x1 = static_cast<int>(std::floor(std::max(a.x(), b.x()) / cell_));
  const int y0 = static_cast<int>(std::floor(std::min(a.y(), b.y()) / cell_));
  const int y1 = static_cast<int>(std::floor(std::max(a.y(), b.y()) / cell_));
  for (int cx = x0; cx <= x1 && cx - x0 < 64; ++cx)
    for (int cy = y0; cy <= y1 && cy - y0 < 64; ++cy) {
      cells_[key(cx, cy)].push_back(wall);
      keys.push_back(key(cx, cy));
    }
}

std::vector<int> WallGrid::near(const Eigen::Vector2d& c, double radius) const {
  std::vector<int> out;
  const int x0 = static_cast<int>(std::floor((c.x() - radius) / cell_));
  const int x1 = static_cast<int>(std::floor((c.x() + radius) / cell_));
  const int y0 = static_cast<int>(std::floor((c.y() - radius) / cell_));
  const int y1 = static_cast<int>(std::floor((c.y() + radius) / cell_));
  for (int cx = x0; cx <= x1; ++cx)
    for (int cy = y0; cy <= y1; ++cy)
      if (auto it = cells_.find(key(cx, cy)); it != cells_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace wallslam::filters
