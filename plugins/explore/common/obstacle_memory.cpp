#include "obstacle_memory.hpp"

#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::explore {

int ObstacleMemory::bin_of(double bearing) {
  const double deg = geometry::rad2deg(geometry::wrap_angle(bearing));  // (-180, 180]
  int b = static_cast<int>(std::floor(deg + 180.0));
  return ((b % kBins) + kBins) % kBins;
}

void ObstacleMemory::put(const Vec2& p) {
  if (!p.allFinite() || p.norm() > max_range_) return;
  Bin& b = bins_[static_cast<std::size_t>(bin_of(std::atan2(p.y(), p.x())))];
  b.seen = true;
  if (!b.point || p.norm() < b.point->norm()) b.point = p;
}

void ObstacleMemory::move(const geometry::Pose2& delta) {
  std::array<Bin, kBins> old = bins_;
  bins_ = {};
  for (const Bin& b : old) {
    if (!b.point) continue;
    put(delta.inverse_transform(*b.point));
  }
  // Bins seen free stay seen (their contents are unknown after the move,
  // but a fresh reading will cover the front again).
  for (int i = 0; i < kBins; ++i)
    if (old[static_cast<std::size_t>(i)].seen) bins_[static_cast<std::size_t>(i)].seen = true;
}

void ObstacleMemory::clear_bin_range(double from, double to) {
  const int a = bin_of(from), n = static_cast<int>(std::ceil(geometry::rad2deg(to - from))) + 1;
  for (int k = 0; k < n && k < kBins; ++k) {
    Bin& b = bins_[static_cast<std::size_t>((a + k) % kBins)];
    b.point.reset();
    b.seen = true;
  }
}

void ObstacleMemory::replace(double from, double to, const std::vector<Vec2>& points) {
  clear_bin_range(from, to);
  for (const auto& p : points) put(p);
}


std::vector<Vec2> ObstacleMemory::points() const {
  std::vector<Vec2> out;
  for (const Bin& b : bins_)
    if (b.point) out.push_back(*b.point);
  return out;
}

bool ObstacleMemory::covered(double from, double to) const {
  const int a = bin_of(from), n = static_cast<int>(std::floor(geometry::rad2deg(to - from)));
  for (int k = 0; k < n && k < kBins; ++k)
    if (!bins_[static_cast<std::size_t>((a + k) % kBins)].seen) return false;
  return true;
}

int ObstacleMemory::covered_bins() const {
  int n = 0;
  for (const Bin& b : bins_) n += b.seen;
  return n;
}

}  // namespace wallslam::explore
