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
  auto& b = bins_[static_cast<std::size_t>(bin_of(std::atan2(p.y(), p.x())))];
  if (!b || p.norm() < b->norm()) b = p;
}

void ObstacleMemory::move(const geometry::Pose2& delta) {
  const auto old = bins_;
  bins_ = {};
  for (const auto& b : old)
    if (b) put(delta.inverse_transform(*b));
}

template <class F>
void ObstacleMemory::for_each_bin(double from, double to, F&& f) {
  const int a = bin_of(from), n = static_cast<int>(std::ceil(geometry::rad2deg(to - from))) + 1;
  for (int k = 0; k < n && k < kBins; ++k) f(static_cast<std::size_t>((a + k) % kBins));
}

void ObstacleMemory::clear_bin_range(double from, double to) {
  for_each_bin(from, to, [&](std::size_t i) { bins_[i].reset(); });
}

void ObstacleMemory::replace(double from, double to, const std::vector<Vec2>& points) {
  clear_bin_range(from, to);
  for (const auto& p : points) put(p);
}

void ObstacleMemory::replace_cone(const Vec2& apex, double direction, double half_angle, double range,
                                  const std::optional<Vec2>& echo, double near) {
  // The bins `replace` would clear: the cone's bearings from the centre.
  const Vec2 tip = apex + range * Vec2(std::cos(direction), std::sin(direction));
  const double bearing = std::atan2(tip.y(), tip.x());
  std::array<bool, kBins> spanned{};
  for_each_bin(bearing - half_angle, bearing + half_angle, [&](std::size_t i) { spanned[i] = true; });
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    auto& b = bins_[i];
    if (!b) continue;
    if (b->norm() >= near) {
      if (spanned[i]) b.reset();
      continue;
    }
    const Vec2 d = *b - apex;
    if (std::abs(geometry::angle_diff(std::atan2(d.y(), d.x()), direction)) <= half_angle && d.norm() < range) b.reset();
  }
  if (echo) put(*echo);
}

std::vector<Vec2> ObstacleMemory::points() const {
  std::vector<Vec2> out;
  for (const auto& b : bins_)
    if (b) out.push_back(*b);
  return out;
}

}  // namespace wallslam::explore
