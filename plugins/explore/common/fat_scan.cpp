#include "fat_scan.hpp"

#include <algorithm>
#include <cmath>

namespace wallslam::explore {

double fat_scan(const std::vector<Vec2>& obstacles, double bearing, double width, double max_length) {
  const Vec2 u(std::cos(bearing), std::sin(bearing)), n(-u.y(), u.x());
  double length = max_length;
  for (const auto& p : obstacles) {
    const double along = u.dot(p);
    if (along <= 0 || along >= length) continue;
    if (std::abs(n.dot(p)) <= width / 2) length = along;
  }
  return length;
}

std::vector<double> fat_scans(const std::vector<Vec2>& obstacles, double width, double max_length, double step) {
  const int n = static_cast<int>(std::round(2 * M_PI / step));
  std::vector<double> out(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) out[static_cast<std::size_t>(k)] = fat_scan(obstacles, -M_PI + k * step, width, max_length);
  return out;
}

}  // namespace wallslam::explore
