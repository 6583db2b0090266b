#include "wallslam/eval/map_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <Eigen/Geometry>

#include "wallslam/error.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/segment_grid.hpp"

namespace wallslam::eval {

using geometry::Segment;
using geometry::SegmentGrid;
using geometry::Vec2;

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

double line_angle_diff(const Vec2& u, const Vec2& v) {
  // Undirected: walls have no orientation.
  const double a = std::abs(geometry::angle_diff(std::atan2(u.y(), u.x()), std::atan2(v.y(), v.x())));
  return std::min(a, geometry::kPi - a);
}

// How well `pose` sees the survey point p on a wall of direction `along`:
// 0 not at all (range, field of view, line of sight past the obstacles; the
// wall's own building may end the ray at the point), 1 in view, 2 in view
// and sampled densely enough to show a line.
int view(const Vec2& p, const Vec2& along, const Eigen::Vector3d& pose, const SegmentGrid& obstacle_edges,
         const SurveyOptions& o) {
  const Vec2 from = pose.head<2>();
  const Vec2 d = p - from;
  const double r = d.norm();
  if (r > o.max_range || r < 0.1) return 0;
  if (std::abs(geometry::angle_diff(std::atan2(d.y(), d.x()), pose.z())) > o.fov / 2) return 0;
  const Segment ray{from, from + d * ((r - 0.05) / r)};
  if (obstacle_edges.any_crossing(ray)) return 0;
  // Beams r * spacing apart across the ray land 1/sin(grazing) further apart on the wall.
  const double grazing = std::abs(geometry::cross(along.normalized(), d / r));
  return r * o.beam_spacing <= o.max_point_spacing * grazing ? 2 : 1;
}

// Cells of the grids the measures search: a few metres, what a query reaches.
constexpr double kSurveyCell = 4.0;

Vec2 corner(const Vec2& p, double r) { return p + Vec2(r, r); }

}  // namespace

SurveyMetrics survey_metrics(const map::MapFile& map, const std::vector<Segment>& survey,
                             const std::vector<geometry::Polygon>& obstacles,
                             const std::vector<Eigen::Vector3d>& path, const SurveyOptions& o) {
  return sampled_survey_metrics(map, survey, sample_survey(survey, obstacles, path, o), o);
}

std::vector<SurveySample> sample_survey(const std::vector<Segment>& survey,
                                        const std::vector<geometry::Polygon>& obstacles,
                                        const std::vector<Eigen::Vector3d>& path, const SurveyOptions& o) {
  std::vector<Segment> edges, viewpoints;
  for (const auto& poly : obstacles)
    for (const auto& e : geometry::polygon_edges(poly)) edges.push_back(e);
  for (const auto& pose : path) viewpoints.push_back({pose.head<2>(), pose.head<2>()});
  const SegmentGrid edge_grid(std::move(edges), kSurveyCell), view_grid(std::move(viewpoints), o.max_range / 2);
  std::vector<std::uint32_t> near;
  std::vector<SurveySample> samples;
  for (std::size_t k = 0; k < survey.size(); ++k) {
    const Segment& s = survey[k];
    const int n = std::max(1, static_cast<int>(std::ceil(s.length() / o.sample_step)));
    const double piece = s.length() / n;
    for (int i = 0; i < n; ++i) {
      const Vec2 p = s.a + (s.b - s.a) * ((i + 0.5) / n);
      int best = path.empty() ? 2 : 0;
      // Viewpoints out of range see nothing: only those near are asked.
      view_grid.candidates(corner(p, -o.max_range), corner(p, o.max_range), near);
      for (std::size_t j = 0; j < near.size() && best < 2; ++j)
        best = std::max(best, view(p, s.b - s.a, path[near[j]], edge_grid, o));
      samples.push_back({p, k, piece, best});
    }
  }
  return samples;
}

SurveyMetrics sampled_survey_metrics(const map::MapFile& map, const std::vector<Segment>& survey,
                                     const std::vector<SurveySample>& samples, const SurveyOptions& o) {
  SurveyMetrics m;
  std::vector<Segment> walls;
  for (const auto& w : map.walls)
    if (!map.points[static_cast<std::size_t>(w.points[0])].landmark) walls.push_back({map.end(w, 0), map.end(w, 1)});
  m.map_walls = walls.size();

  // Each map wall against the survey wall it lies on. A survey wall within
  // match_distance of the wall's line on average, their extents
  // overlapping, comes within twice that of the wall itself.
  const SegmentGrid survey_grid(survey, kSurveyCell);
  std::vector<std::uint32_t> near;
  std::vector<double> end_errors;
  for (std::size_t k = 0; k < map.walls.size(); ++k) {
    const auto& w = map.walls[k];
    const Vec2 a = map.end(w, 0), b = map.end(w, 1);
    if ((b - a).norm() < 1e-6) continue;
    const Segment* best = nullptr;
    double best_d = o.match_distance;
    survey_grid.candidates(corner(a.cwiseMin(b), -2 * o.match_distance), corner(a.cwiseMax(b), 2 * o.match_distance),
                           near);
    for (const std::uint32_t i : near) {
      const Segment& s = survey[i];
      if (line_angle_diff(b - a, s.b - s.a) > o.match_angle) continue;
      const Vec2 u = (s.b - s.a).normalized(), n(-u.y(), u.x());
      const double da = std::abs(n.dot(a - s.a)), db = std::abs(n.dot(b - s.a));
      // The extents must overlap along the survey wall.
      const double ta = u.dot(a - s.a), tb = u.dot(b - s.a), len = s.length();
      if (std::max(ta, tb) < 0 || std::min(ta, tb) > len) continue;
      const double d = 0.5 * (da + db);
      if (d < best_d) {
        best_d = d;
        best = &s;
      }
    }
    if (!best) continue;
    ++m.matched_walls;
    for (int e = 0; e < 2; ++e) {
      if (!w.end_real[e]) continue;
      const Vec2 p = map.end(w, e);
      end_errors.push_back(std::min((p - best->a).norm(), (p - best->b).norm()));
    }
  }
  m.real_ends = end_errors.size();
  m.endpoint_err_median = quantile(end_errors, 0.5);
  m.endpoint_err_p90 = quantile(end_errors, 0.9);

  // Coverage of the survey wall length the path could see.
  const SegmentGrid wall_grid(walls, kSurveyCell);
  for (const auto& sample : samples) {
    if (sample.view == 0) continue;
    const Segment& s = survey[sample.wall];
    bool mapped = false;
    wall_grid.candidates(corner(sample.p, -o.coverage_distance), corner(sample.p, o.coverage_distance), near);
    for (const std::uint32_t i : near) {
      const Segment& w = walls[i];
      if (geometry::point_segment_distance(sample.p, w) <= o.coverage_distance &&
          line_angle_diff(w.b - w.a, s.b - s.a) <= o.match_angle) {
        mapped = true;
        break;
      }
    }
    m.in_range_length += sample.length;
    if (mapped) m.in_range_mapped += sample.length;
    if (sample.view < 2) continue;
    m.seen_length += sample.length;
    if (mapped) m.mapped_length += sample.length;
  }
  return m;
}

namespace {

// Points sampled along the map walls, each with its wall's direction.
using WallSample = std::pair<Vec2, Vec2>;

std::vector<WallSample> wall_samples(const map::MapFile& map, double step) {
  std::vector<WallSample> samples;
  for (const auto& w : map.walls) {
    const Vec2 a = map.end(w, 0), b = map.end(w, 1);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int i = 0; i <= n; ++i) samples.push_back({a + (b - a) * (double(i) / n), b - a});
  }
  return samples;
}

// One Gauss-Newton system of the point-to-line fit at `motion`: samples
// matched to the nearest parallel survey wall within `gate`, Cauchy
// weights, so that walls the survey does not have (cars, fences, the
// ground) pull little. `support` is the sum of the weights.
struct FitSystem {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  int matched = 0;
  double support = 0;
};

FitSystem fit_system(const std::vector<WallSample>& samples, const SegmentGrid& survey, const geometry::Pose2& motion,
                     double gate, const SurveyOptions& o) {
  constexpr double kScale = 0.2;  // m
  FitSystem f;
  std::vector<std::uint32_t> near;
  for (const auto& [p0, dir0] : samples) {
    const Vec2 p = motion.transform(p0);
    const Vec2 dir = Eigen::Rotation2Dd(motion.theta) * dir0;
    const Segment* best = nullptr;
    double best_d = gate;
    survey.candidates(corner(p, -gate), corner(p, gate), near);
    for (const std::uint32_t i : near) {
      const Segment& s = survey.segments()[i];
      if (line_angle_diff(dir, s.b - s.a) > o.match_angle) continue;
      const double d = geometry::point_segment_distance(p, s);
      if (d < best_d) {
        best_d = d;
        best = &s;
      }
    }
    if (!best) continue;
    const Vec2 u = (best->b - best->a).normalized(), n(-u.y(), u.x());
    const double r = n.dot(p - best->a);
    const Eigen::Vector3d J(n.dot(Vec2(-p.y(), p.x())), n.x(), n.y());
    const double w = 1.0 / (1.0 + (r / kScale) * (r / kScale));
    f.H += w * J * J.transpose();
    f.g += w * J * r;
    f.support += w;
    ++f.matched;
  }
  return f;
}

constexpr int kFitIterations = 20;

// Wide matches first (twice match_distance), the final ones within half of it.
double fit_gate(int iteration, const SurveyOptions& o) {
  return o.match_distance * (0.5 + 1.5 * (kFitIterations - 1 - iteration) / (kFitIterations - 1));
}

geometry::Pose2 fit_from(const std::vector<WallSample>& samples, const SegmentGrid& survey, geometry::Pose2 total,
                         const SurveyOptions& o) {
  for (int it = 0; it < kFitIterations; ++it) {
    const FitSystem f = fit_system(samples, survey, total, fit_gate(it, o), o);
    if (f.matched < 3) break;
    const Eigen::Vector3d step = -(f.H + 1e-9 * Eigen::Matrix3d::Identity()).ldlt().solve(f.g);
    total = geometry::Pose2{step(1), step(2), step(0)}.compose(total);
    if (step.norm() < 1e-9) break;
  }
  return total;
}

}  // namespace

geometry::Pose2 align_map_to_survey(const map::MapFile& map, const std::vector<Segment>& survey,
                                    const SurveyOptions& o, const std::optional<geometry::Pose2>& hint) {
  const std::vector<WallSample> samples = wall_samples(map, o.sample_step);
  if (samples.size() < 3 || survey.empty()) return {};
  const SegmentGrid grid(survey, kSurveyCell);
  const geometry::Pose2 plain = fit_from(samples, grid, {}, o);
  if (!hint) return plain;
  const geometry::Pose2 hinted = fit_from(samples, grid, *hint, o);
  const auto support = [&](const geometry::Pose2& m) {
    return fit_system(samples, grid, m, fit_gate(kFitIterations - 1, o), o).support;
  };
  return support(hinted) > support(plain) ? hinted : plain;
}

std::vector<LandmarkTruth> read_mrpt_landmarks(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(core::SourceLocation(file.string()), "cannot read the landmark ground truth");
  std::vector<LandmarkTruth> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '%') continue;
    std::istringstream ss(line);
    std::vector<double> v;
    double x;
    while (ss >> x) v.push_back(x);
    if (!ss.eof() || v.size() < 4)
      throw core::InputError(core::SourceLocation(file.string(), number),
                             "expected numbers: x y z ... id (a landmark ground-truth line)");
    out.push_back({static_cast<int>(std::lround(v.back())), {v[0], v[1]}});
  }
  return out;
}

LandmarkMetrics landmark_metrics(const map::MapFile& map, const std::vector<LandmarkTruth>& truth) {
  std::unordered_map<int, Vec2> by_label;
  for (const auto& p : map.points)
    if (p.landmark && p.label >= 0) by_label[p.label] = p.xy;
  LandmarkMetrics m;
  double sum = 0, sum2 = 0;
  for (const auto& t : truth) {
    auto it = by_label.find(t.id);
    if (it == by_label.end()) {
      ++m.missing;
      continue;
    }
    const double e = (it->second - t.xy).norm();
    ++m.matched;
    sum += e;
    sum2 += e * e;
    m.err_max = std::max(m.err_max, e);
  }
  if (m.matched) {
    m.err_mean = sum / static_cast<double>(m.matched);
    m.err_rmse = std::sqrt(sum2 / static_cast<double>(m.matched));
  }
  return m;
}

}  // namespace wallslam::eval
