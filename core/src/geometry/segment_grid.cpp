#include "wallslam/geometry/segment_grid.hpp"

#include <algorithm>
#include <cmath>

namespace wallslam::geometry {

namespace {

constexpr double kMaxCells = 4e6;

}  // namespace

SegmentGrid::SegmentGrid(std::vector<Segment> segments, double cell) : segments_(std::move(segments)) {
  if (segments_.empty()) return;
  Vec2 lo = segments_.front().a, hi = lo;
  for (const auto& s : segments_) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  const Vec2 extent = hi - lo;
  cell_ = std::max({cell, std::sqrt(extent.x() * extent.y() / kMaxCells), 1e-3});
  origin_ = lo;
  nx_ = static_cast<int>(extent.x() / cell_) + 1;
  ny_ = static_cast<int>(extent.y() / cell_) + 1;
  cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    // Cells of the bounding box; long diagonal walls are few.
    for (int r = row(std::min(s.a.y(), s.b.y())); r <= row(std::max(s.a.y(), s.b.y())); ++r)
      for (int c = column(std::min(s.a.x(), s.b.x())); c <= column(std::max(s.a.x(), s.b.x())); ++c)
        cells_[static_cast<std::size_t>(r) * nx_ + c].push_back(static_cast<std::uint32_t>(i));
  }
}

int SegmentGrid::column(double x) const {
  return static_cast<int>(std::clamp(std::floor((x - origin_.x()) / cell_), 0.0, double(nx_ - 1)));
}

int SegmentGrid::row(double y) const {
  return static_cast<int>(std::clamp(std::floor((y - origin_.y()) / cell_), 0.0, double(ny_ - 1)));
}

void SegmentGrid::candidates(const Vec2& lo, const Vec2& hi, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (cells_.empty() || hi.x() < origin_.x() || hi.y() < origin_.y() || lo.x() > origin_.x() + nx_ * cell_ ||
      lo.y() > origin_.y() + ny_ * cell_)
    return;
  for (int r = row(lo.y()); r <= row(hi.y()); ++r)
    for (int c = column(lo.x()); c <= column(hi.x()); ++c) {
      const auto& in = cells_[static_cast<std::size_t>(r) * nx_ + c];
      out.insert(out.end(), in.begin(), in.end());
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  // The cells are coarse: drop what the box does not reach.
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](std::uint32_t i) {
                             const Segment& s = segments_[i];
                             return std::max(s.a.x(), s.b.x()) < lo.x() || std::min(s.a.x(), s.b.x()) > hi.x() ||
                                    std::max(s.a.y(), s.b.y()) < lo.y() || std::min(s.a.y(), s.b.y()) > hi.y();
                           }),
            out.end());
}

bool SegmentGrid::any_crossing(const Segment& s) const {
  if (cells_.empty()) return false;
  // Cell by cell over the bounding box: a segment in two cells is tried
  // twice, which costs less than gathering them to try once.
  const Vec2 lo = s.a.cwiseMin(s.b), hi = s.a.cwiseMax(s.b);
  for (int r = row(lo.y()); r <= row(hi.y()); ++r)
    for (int c = column(lo.x()); c <= column(hi.x()); ++c)
      for (const std::uint32_t i : cells_[static_cast<std::size_t>(r) * nx_ + c])
        if (segments_intersect(s, segments_[i])) return true;
  return false;
}

}  // namespace wallslam::geometry
