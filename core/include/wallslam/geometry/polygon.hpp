#pragma once
// Planar points, segments and polygons.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace wallslam::geometry {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;  // vertices in order, not repeated at the end

struct Segment {
  Vec2 a, b;
  double length() const { return (b - a).norm(); }
};

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Parameter t in [0, max_t] along the ray o + t*d (d need not be unit) where it
// crosses segment s, if it does.
std::optional<double> ray_segment(const Vec2& o, const Vec2& d, const Segment& s, double max_t);
// Entry parameter of the ray o + t*d (|d| = 1) into the circle, if any in [0, max_t].
std::optional<double> ray_circle(const Vec2& o, const Vec2& d, const Vec2& c, double r, double max_t);

bool segments_intersect(const Segment& p, const Segment& q);
double point_segment_distance(const Vec2& p, const Segment& s);
bool point_in_polygon(const Vec2& p, const Polygon& poly);
double polygon_area(const Polygon& poly);  // signed, > 0 counter-clockwise
// Index pairs (i, j) of non-adjacent edges that cross; empty for a simple polygon.
std::optional<std::pair<int, int>> self_intersection(const Polygon& poly);
std::vector<Segment> polygon_edges(const Polygon& poly);
double distance_to_polygon(const Vec2& p, const Polygon& poly);  // to the boundary

}  // namespace wallslam::geometry
