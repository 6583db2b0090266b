#include "explore_drawing.hpp"

#include <algorithm>

#include "wallslam/canvas/figure.hpp"

namespace wallslam::sinks {

namespace {

bool has_region(const ExploreScene& s) { return s.region[2] > s.region[0] && s.region[3] > s.region[1]; }

// What the picture spans: everything seen and driven, and the region, but
// no more than 20 m of a region far larger than the site.
void frame(canvas::Figure& f, const ExploreScene& s) {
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
  for (const auto& w : s.map.walls) {
    grow(s.map.end(w, 0));
    grow(s.map.end(w, 1));
  }
  if (e[0] > e[2]) e = {-10, -10, 10, 10};
  if (has_region(s)) {
    e[0] = std::max(std::min(e[0], s.region[0]), e[0] - 20);
    e[1] = std::max(std::min(e[1], s.region[1]), e[1] - 20);
    e[2] = std::min(std::max(e[2], s.region[2]), e[2] + 20);
    e[3] = std::min(std::max(e[3], s.region[3]), e[3] + 20);
  }
  f.set_extent(e[0] - 3, e[1] - 3, e[2] + 3, e[3] + 3);
}

}  // namespace

bool write_explore_png(const ExploreScene& s, const std::string& file) {
  namespace st = canvas::style;
  canvas::Figure f(s.title.empty() ? "Exploration" : s.title, s.subtitle);
  f.set_scale(s.px_per_m);
  frame(f, s);
  if (has_region(s))
    f.polyline({{s.region[0], s.region[1]}, {s.region[2], s.region[1]}, {s.region[2], s.region[3]}, {s.region[0], s.region[3]}},
               st::region(), "region", true);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> survey, walls;
  for (const auto& w : s.survey) survey.emplace_back(w.a, w.b);
  for (const auto& w : s.map.walls) walls.emplace_back(s.map.end(w, 0), s.map.end(w, 1));
  f.segments(survey, st::survey_wall(), "survey walls");
  f.polyline(s.truth, st::truth(), "true path");
  f.polyline(s.path, st::estimate(), "estimated path");
  f.segments(walls, st::map_wall(), "map walls");
  std::vector<Eigen::Vector2d> closed, open;
  for (const auto& d : s.decisions) (d.open > 0 ? open : closed).push_back(d.at);
  f.marks(closed, {st::kGreen, 0.6, 4, false}, "decision points: all choices followed");
  f.marks(open, {st::kOrange, 0.6, 5, true}, "decision points: choices left open");
  if (!s.path.empty()) {
    f.marks({s.path.front()}, {st::kBlack, 1.2, 6, false}, "start");
    f.marks({s.path.back()}, {st::kVermillion, 1.2, 6, true}, "end");
  }
  return f.write_png(file);
}

}  // namespace wallslam::sinks
