#pragma once
// Segments (or points, as segments of no length) bucketed in a uniform grid,
// so that asking which of them come near a point, a box or a ray costs what
// lies near it rather than what the whole site holds: a city's survey has
// thousands of walls and its drive tens of thousands of viewpoints.

#include <cstdint>
#include <vector>

#include "wallslam/geometry/polygon.hpp"

namespace wallslam::geometry {

class SegmentGrid {
 public:
  // `cell` in metres; made coarser when the segments' extent would need
  // more than a few million cells.
  SegmentGrid(std::vector<Segment> segments, double cell);

  // Ascending indices of the segments whose bounding box meets the box
  // [lo, hi]: every segment that comes within it (and a few that do not).
  // Ascending, so that a search over them meets ties in the order a search
  // over all the segments would.
  void candidates(const Vec2& lo, const Vec2& hi, std::vector<std::uint32_t>& out) const;
  // Does any segment cross `s` (segments_intersect)?
  bool any_crossing(const Segment& s) const;

  const std::vector<Segment>& segments() const { return segments_; }

 private:
  int column(double x) const;
  int row(double y) const;

  std::vector<Segment> segments_;
  Vec2 origin_{0, 0};
  double cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace wallslam::geometry
