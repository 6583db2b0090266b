#include "map_drawing.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "wallslam/canvas/figure.hpp"

namespace wallslam::sinks {

namespace {

// Semi-axes (2 sigma) and the angle of the major axis of a 2x2 covariance.
struct Ellipse {
  double a, b, angle;
};
Ellipse two_sigma(const Eigen::Matrix2d& c) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(c);
  const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(0.0);
  const Eigen::Vector2d major = es.eigenvectors().col(1);
  return {2 * std::sqrt(ev(1)), 2 * std::sqrt(ev(0)), std::atan2(major.y(), major.x())};
}

}  // namespace

canvas::Figure map_figure(const MapScene& s) {
  namespace st = canvas::style;
  canvas::Figure f(s.title, s.subtitle);
  f.set_scale(s.px_per_m);
  f.points(s.scan_points, st::laser_point(), "laser points");
  f.segments(s.survey, st::survey_wall(), "survey walls");
  f.polyline(s.truth, st::truth(), "true path");
  f.polyline(s.path, st::estimate(), "estimated path");
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> walls;
  std::vector<Eigen::Vector2d> real_ends, landmarks;
  for (const auto& w : s.map.walls) {
    walls.emplace_back(s.map.end(w, 0), s.map.end(w, 1));
    for (int k = 0; k < 2; ++k)
      if (w.end_real[k]) real_ends.push_back(s.map.end(w, k));
  }
  for (const auto& p : s.map.points)
    if (p.landmark) landmarks.push_back(p.xy);
  f.segments(walls, st::map_wall(), "map walls");
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> removed;
  for (const auto& r : s.map.removed) removed.emplace_back(r.a, r.b);
  f.segments(removed, st::removed_wall(), "removed walls (seen through)");
  f.marks(real_ends, st::wall_end(), "seen wall ends");
  f.marks(landmarks, st::landmark(), "landmarks");
  if (s.covariance)
    for (const auto& p : s.map.points) {
      const Ellipse e = two_sigma(p.cov);
      f.ellipse(p.xy, e.a, e.b, e.angle, {st::kGreen, 1, canvas::Dash::Solid}, "2-sigma ellipses");
    }
  return f;
}

bool write_map_png(const MapScene& s, const std::string& file) { return map_figure(s).write_png(file); }
bool write_map_svg(const MapScene& s, const std::string& file) { return map_figure(s).write_svg(file); }

}  // namespace wallslam::sinks
