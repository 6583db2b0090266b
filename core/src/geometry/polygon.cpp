#include <algorithm>
#include <cmath>

#include "wallslam/geometry/polygon.hpp"

namespace wallslam::geometry {

std::optional<double> ray_segment(const Vec2& o, const Vec2& d, const Segment& s, double max_t) {
  const Vec2 e = s.b - s.a;
  const double den = cross(d, e);
  if (std::abs(den) < 1e-15) return std::nullopt;  // parallel
  const Vec2 w = s.a - o;
  const double t = cross(w, e) / den;
  const double u = cross(w, d) / den;
  if (t < 0 || t > max_t || u < 0 || u > 1) return std::nullopt;
  return t;
}

std::optional<double> ray_circle(const Vec2& o, const Vec2& d, const Vec2& c, double r, double max_t) {
  const Vec2 w = o - c;
  const double b = w.dot(d);
  const double cc = w.squaredNorm() - r * r;
  const double disc = b * b - cc;
  if (disc < 0) return std::nullopt;
  const double sq = std::sqrt(disc);
  double t = -b - sq;
  if (t < 0) t = -b + sq;  // starts inside: exit point
  if (t < 0 || t > max_t) return std::nullopt;
  return t;
}

static int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = cross(b - a, c - a);
  if (std::abs(v) < 1e-12) return 0;
  return v > 0 ? 1 : -1;
}

static bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) - 1e-12 <= p.x() && p.x() <= std::max(a.x(), b.x()) + 1e-12 &&
         std::min(a.y(), b.y()) - 1e-12 <= p.y() && p.y() <= std::max(a.y(), b.y()) + 1e-12;
}

bool segments_intersect(const Segment& p, const Segment& q) {
  const int o1 = orientation(p.a, p.b, q.a), o2 = orientation(p.a, p.b, q.b);
  const int o3 = orientation(q.a, q.b, p.a), o4 = orientation(q.a, q.b, p.b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(p.a, p.b, q.a)) return true;
  if (o2 == 0 && on_segment(p.a, p.b, q.b)) return true;
  if (o3 == 0 && on_segment(q.a, q.b, p.a)) return true;
  if (o4 == 0 && on_segment(q.a, q.b, p.b)) return true;
  return false;
}

double point_segment_distance(const Vec2& p, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double l2 = e.squaredNorm();
  if (l2 <= 0) return (p - s.a).norm();
  const double t = std::clamp((p - s.a).dot(e) / l2, 0.0, 1.0);
  return (p - (s.a + t * e)).norm();
}

bool point_in_polygon(const Vec2& p, const Polygon& poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double polygon_area(const Polygon& poly) {
  double a = 0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) a += cross(poly[j], poly[i]);
  return a / 2;
}

std::vector<Segment> polygon_edges(const Polygon& poly) {
  std::vector<Segment> edges;
  for (std::size_t i = 0; i < poly.size(); ++i) edges.push_back({poly[i], poly[(i + 1) % poly.size()]});
  return edges;
}

std::optional<std::pair<int, int>> self_intersection(const Polygon& poly) {
  const auto edges = polygon_edges(poly);
  const int n = static_cast<int>(edges.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segments_intersect(edges[i], edges[j])) return std::make_pair(i, j);
    }
  return std::nullopt;
}

double distance_to_polygon(const Vec2& p, const Polygon& poly) {
  double d = 1e300;
  for (const auto& e : polygon_edges(poly)) d = std::min(d, point_segment_distance(p, e));
  return d;
}

}  // namespace wallslam::geometry
