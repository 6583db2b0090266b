#include "explore_drawing.hpp"

#include <algorithm>

#include "wallslam/canvas/canvas.hpp"

namespace wallslam::sinks {

namespace {

const cv::Scalar kRegion{230, 200, 150}, kSurvey{170, 170, 170}, kTruth{0, 0, 0}, kPath{40, 40, 220},
    kWall{20, 20, 20}, kClosed{60, 170, 60}, kOpen{0, 140, 255};

bool has_region(const ExploreScene& s) { return s.region[2] > s.region[0] && s.region[3] > s.region[1]; }

// What the picture spans: the region if any (limited to what was seen and
// driven, for regions far larger than the site), else everything drawn.
std::array<double, 4> extent_of(const ExploreScene& s) {
  std::array<double, 4> e{1e300, 1e300, -1e300, -1e300};
  auto grow = [&](const Eigen::Vector2d& p) {
    if (!p.allFinite()) return;
    e[0] = std::min(e[0], p.x());
    e[1] = std::min(e[1], p.y());
    e[2] = std::max(e[2], p.x());
    e[3] = std::max(e[3], p.y());
  };
  for (const auto& p : s.path) grow(p);
  for (const auto& p : s.truth) grow(p);
  for (const auto& w : s.survey) {
    grow(w.a);
    grow(w.b);
  }
  if (e[0] > e[2]) e = {-10, -10, 10, 10};
  if (has_region(s)) {
    e[0] = std::max(std::min(e[0], s.region[0]), e[0] - 20);
    e[1] = std::max(std::min(e[1], s.region[1]), e[1] - 20);
    e[2] = std::min(std::max(e[2], s.region[2]), e[2] + 20);
    e[3] = std::min(std::max(e[3], s.region[3]), e[3] + 20);
  }
  // Headroom above for the title and legend.
  return {e[0] - 5, e[1] - 5, e[2] + 5, e[3] + 5 + 190 / s.px_per_m};
}

}  // namespace

bool write_explore_png(const ExploreScene& s, const std::string& file) {
  const auto e = extent_of(s);
  canvas::Canvas canvas(e[0], e[1], e[2], e[3], s.px_per_m, 60);
  if (has_region(s)) {
    const std::vector<Eigen::Vector2d> box{
        {s.region[0], s.region[1]}, {s.region[2], s.region[1]}, {s.region[2], s.region[3]}, {s.region[0], s.region[3]}};
    canvas.polyline(box, kRegion, 3, true);
  }
  for (const auto& w : s.survey) canvas.dashed(w.a, w.b, kSurvey, 2, 1.0);
  if (s.truth.size() > 1) canvas.polyline(s.truth, kTruth, 1);
  if (s.path.size() > 1) canvas.polyline(s.path, kPath, 1);
  for (const auto& w : s.map.walls) canvas.line(s.map.end(w, 0), s.map.end(w, 1), kWall, 2);
  for (const auto& d : s.decisions) canvas.dot(d.at, 0.6, d.open > 0 ? kOpen : kClosed, 3);
  if (!s.path.empty()) {
    canvas.dot(s.path.front(), 1.2, {0, 160, 0}, 5);
    canvas.dot(s.path.back(), 1.2, {0, 0, 200}, 5);
  }
  int y = 20;
  auto legend = [&](const std::string& text, cv::Scalar color) {
    cv::line(canvas.image(), {10, y - 5}, {40, y - 5}, color, 3);
    canvas.text(text, {48, y});
    y += 20;
  };
  if (!s.title.empty()) {
    canvas.text(s.title, {10, y});
    y += 22;
  }
  if (has_region(s)) legend("region", kRegion);
  legend("map walls", kWall);
  if (!s.survey.empty()) legend("survey walls", kSurvey);
  if (!s.truth.empty()) legend("true path", kTruth);
  if (!s.path.empty()) legend("estimated path (start green, end red)", kPath);
  if (!s.decisions.empty()) {
    legend("decision points: done", kClosed);
    legend("decision points: choices open", kOpen);
  }
  canvas.scale_bar();
  return canvas.write(file);
}

}  // namespace wallslam::sinks
