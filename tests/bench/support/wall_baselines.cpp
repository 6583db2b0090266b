#include "wall_baselines.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace wallslam::bench {

using features::Line;
using features::ScanPoints;
using features::SegmentOptions;
using features::WallSegment;

std::vector<WallSegment> opencv_hough_walls(const ScanPoints& scan, int max_lines, const SegmentOptions& options) {
  std::vector<int> available;
  for (const auto& p : scan.beams)
    if (p.valid && p.range > 0.3) available.push_back(p.beam);
  std::vector<WallSegment> out;
  for (int k = 0; k < max_lines && available.size() >= 6; ++k) {
    std::vector<cv::Point2f> pts;
    for (int b : available) pts.emplace_back(float(scan.beams[b].h.x()), float(scan.beams[b].h.y()));
    cv::Mat lines;
    // 1 degree, 5 cm cells over +-40 m, at least 6 votes: the strongest line.
    cv::HoughLinesPointSet(pts, lines, 1, 6, -40.0, 40.0, 0.05, 0.0, CV_PI, CV_PI / 180);
    if (lines.empty()) break;
    const cv::Vec3d l = lines.at<cv::Vec3d>(0);
    const auto seg = features::extract_segment(scan, available, Line::normalized(l[1], l[2]), options);
    if (!seg || seg->beams.size() < 6) break;
    std::vector<int> left;
    for (int b : available)
      if (!std::binary_search(seg->beams.begin(), seg->beams.end(), b)) left.push_back(b);
    available.swap(left);
    out.push_back(*seg);
  }
  return out;
}

namespace {

void split(const ScanPoints& scan, const std::vector<int>& run, std::size_t lo, std::size_t hi, double tolerance,
           std::vector<std::pair<std::size_t, std::size_t>>& pieces) {
  const auto& a = scan.beams[run[lo]].h;
  const auto& b = scan.beams[run[hi]].h;
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  double worst = -1;
  std::size_t at = lo;
  for (std::size_t i = lo + 1; i < hi; ++i) {
    const auto& p = scan.beams[run[i]].h;
    const double dist = len > 1e-9 ? std::abs(d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x())) / len : (p - a).norm();
    if (dist > worst) {
      worst = dist;
      at = i;
    }
  }
  if (worst > tolerance && at > lo && at < hi) {
    split(scan, run, lo, at, tolerance, pieces);
    split(scan, run, at, hi, tolerance, pieces);
  } else {
    pieces.emplace_back(lo, hi);
  }
}

}  // namespace

std::vector<WallSegment> split_and_merge_walls(const ScanPoints& scan, double split_distance, int min_points,
                                               const SegmentOptions& options) {
  // Runs of consecutive valid points without a jump.
  std::vector<std::vector<int>> runs(1);
  for (const auto& p : scan.beams) {
    if (!p.valid || p.range <= 0.3) continue;
    if (!runs.back().empty() && (p.h - scan.beams[runs.back().back()].h).norm() > 0.5) runs.emplace_back();
    runs.back().push_back(p.beam);
  }
  std::vector<WallSegment> out;
  for (const auto& run : runs) {
    if (static_cast<int>(run.size()) < min_points) continue;
    std::vector<std::pair<std::size_t, std::size_t>> pieces;
    split(scan, run, 0, run.size() - 1, split_distance, pieces);
    std::vector<WallSegment> segs;
    for (const auto& [lo, hi] : pieces) {
      if (static_cast<int>(hi - lo + 1) < min_points) continue;
      std::vector<int> beams(run.begin() + lo, run.begin() + hi + 1);
      WallSegment s;
      const auto fitted = features::extract_segment(scan, beams, [&] {
        std::vector<Eigen::Vector2d> pts;
        for (int b : beams) pts.push_back(scan.beams[b].h);
        return features::fit_line(pts, options.noise_floor).line;
      }(), options);
      if (fitted) segs.push_back(*fitted);
    }
    // Merge neighbours on the same line.
    for (std::size_t i = 0; i < segs.size(); ++i) {
      if (!out.empty() && std::abs(out.back().h_fit.line.rho - segs[i].h_fit.line.rho) < 0.1 &&
          std::abs(std::remainder(out.back().h_fit.line.alpha - segs[i].h_fit.line.alpha, 2 * M_PI)) < 0.05)
        out.back() = features::merge_segments(scan, out.back(), segs[i], options);
      else
        out.push_back(segs[i]);
    }
  }
  return out;
}

}  // namespace wallslam::bench
