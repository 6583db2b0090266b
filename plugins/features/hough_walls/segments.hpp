#pragma once
// From a Hough line to a wall segment: the points near the line, split where
// the scan shows a gap (consecutive points more than max_gap apart with a
// beam between them that is not on the line), the longest piece, refitted by
// least squares in both frames.

#include <optional>
#include <vector>

#include "line_fit.hpp"
#include "scan_points.hpp"

namespace wallslam::features {

struct SegmentOptions {
  double inlier_distance = 0.10;  // m, first pass around the Hough line
  double refit_distance = 0.06;   // m, floor of the second pass (else 3 residual std)
  double max_gap = 0.30;          // m
  double noise_floor = 0.01;      // m, per-point noise assumed in the covariances
};

struct WallSegment {
  std::vector<int> beams;         // inliers, in beam order
  LineFit h_fit;                  // horizontal frame
  LineFit raw_fit;                // scan plane
  Vec2 h_first{0, 0}, h_last{0, 0};      // ends on the line (first: lowest beam)
  Vec2 raw_first{0, 0}, raw_last{0, 0};
  double length = 0;              // m, along the line (horizontal)
  double fill = 0;                // inliers / beams spanned
  int span = 0;                   // beams spanned
};

// One segment from the points of two (the same wall seen in two pieces).
WallSegment merge_segments(const ScanPoints& scan, const WallSegment& a, const WallSegment& b,
                           const SegmentOptions& options);

std::optional<WallSegment> extract_segment(const ScanPoints& scan, const std::vector<int>& candidates,
                                           const Line& line, const SegmentOptions& options);

}  // namespace wallslam::features
