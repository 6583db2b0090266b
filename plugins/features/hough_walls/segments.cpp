#include "segments.hpp"

#include <algorithm>
#include <cmath>

namespace wallslam::features {

namespace {

std::vector<int> near_line(const ScanPoints& scan, const std::vector<int>& candidates, const Line& line,
                           double tolerance) {
  std::vector<int> in;
  const Vec2 n = line.normal();
  for (int idx : candidates)
    if (std::abs(n.dot(scan.beams[static_cast<std::size_t>(idx)].h) - line.rho) <= tolerance) in.push_back(idx);
  std::sort(in.begin(), in.end());
  return in;
}

// Beams between two inliers that all returned nothing usable (NaN, dropped),
// and few: a hole in the data, not in the wall. (A return off the line, or
// none at all, between them is a gap.)
constexpr int kMaxInvalidBridged = 3;
bool only_invalid_between(const ScanPoints& scan, int a, int b) {
  if (b - a - 1 > kMaxInvalidBridged) return false;
  for (int k = a + 1; k < b; ++k) {
    const ScanPoint& p = scan.beams[static_cast<std::size_t>(k)];
    if (p.valid || p.no_return) return false;
  }
  return true;
}

// The longest run of inliers without a gap.
std::vector<int> longest_piece(const ScanPoints& scan, const std::vector<int>& inliers, const Line& line,
                               double max_gap) {
  std::vector<int> best, current;
  double best_len = -1;
  const Vec2 dir = line.direction();
  auto along = [&](int idx) { return dir.dot(scan.beams[static_cast<std::size_t>(idx)].h); };
  auto close_piece = [&]() {
    if (current.empty()) return;
    const double len = std::abs(along(current.back()) - along(current.front()));
    if (len > best_len) {
      best_len = len;
      best = current;
    }
    current.clear();
  };
  for (std::size_t k = 0; k < inliers.size(); ++k) {
    if (!current.empty()) {
      const int prev = current.back(), idx = inliers[k];
      const double step = std::abs(along(idx) - along(prev));
      // Adjacent beams are never a gap: the laser's resolution is not a hole;
      // nor are a few beams between them that read nothing.
      if (idx - prev >= 2 && step > max_gap && !only_invalid_between(scan, prev, idx)) close_piece();
    }
    current.push_back(inliers[k]);
  }
  close_piece();
  return best;
}

}  // namespace

namespace {

WallSegment fit_segment(const ScanPoints& scan, std::vector<int> beams, const SegmentOptions& o) {
  std::sort(beams.begin(), beams.end());
  WallSegment s;
  s.beams = std::move(beams);
  std::vector<Vec2> h, raw;
  for (int i : s.beams) {
    h.push_back(scan.beams[static_cast<std::size_t>(i)].h);
    raw.push_back(scan.beams[static_cast<std::size_t>(i)].raw);
  }
  s.h_fit = fit_line(h, o.noise_floor);
  s.raw_fit = fit_line(raw, o.noise_floor);
  s.h_first = s.h_fit.line.project(h.front());
  s.h_last = s.h_fit.line.project(h.back());
  s.raw_first = s.raw_fit.line.project(raw.front());
  s.raw_last = s.raw_fit.line.project(raw.back());
  s.length = (s.h_last - s.h_first).norm();
  s.span = s.beams.back() - s.beams.front() + 1;
  s.fill = double(s.beams.size()) / double(s.span);
  return s;
}

}  // namespace

WallSegment merge_segments(const ScanPoints& scan, const WallSegment& a, const WallSegment& b,
                           const SegmentOptions& o) {
  std::vector<int> beams = a.beams;
  beams.insert(beams.end(), b.beams.begin(), b.beams.end());
  return fit_segment(scan, std::move(beams), o);
}

std::optional<WallSegment> extract_segment(const ScanPoints& scan, const std::vector<int>& candidates,
                                           const Line& line, const SegmentOptions& o) {
  std::vector<int> piece = longest_piece(scan, near_line(scan, candidates, line, o.inlier_distance), line, o.max_gap);
  if (piece.size() < 2) return std::nullopt;
  std::vector<Vec2> pts;
  auto fit_h = [&](const std::vector<int>& idx) {
    pts.clear();
    for (int i : idx) pts.push_back(scan.beams[static_cast<std::size_t>(i)].h);
    return fit_line(pts, o.noise_floor);
  };
  LineFit fit = fit_h(piece);
  // Second pass around the least-squares line.
  const double tol = std::max(o.refit_distance, 3 * fit.residual_std);
  piece = longest_piece(scan, near_line(scan, candidates, fit.line, tol), fit.line, o.max_gap);
  if (piece.size() < 2) return std::nullopt;
  return fit_segment(scan, std::move(piece), o);
}

}  // namespace wallslam::features
