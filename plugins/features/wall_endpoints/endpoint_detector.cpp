#include "endpoint_detector.hpp"

#include <cmath>
#include <optional>

#include "line_fit.hpp"
#include "wallslam/geometry/angles.hpp"

namespace wallslam::features {

namespace msgs = core::msgs;

namespace {

Vec2 end_point(const msgs::wall_observation_t& w, int e) { return e == 0 ? Vec2(w.x0, w.y0) : Vec2(w.x1, w.y1); }

void set_end_point(msgs::wall_observation_t& w, int e, const Vec2& p) {
  (e == 0 ? w.x0 : w.x1) = p.x();
  (e == 0 ? w.y0 : w.y1) = p.y();
}

std::optional<Vec2> intersect(const Line& a, const Line& b) {
  const double det = std::cos(a.alpha) * std::sin(b.alpha) - std::sin(a.alpha) * std::cos(b.alpha);
  if (std::abs(det) < 1e-9) return std::nullopt;
  return Vec2((a.rho * std::sin(b.alpha) - b.rho * std::sin(a.alpha)) / det,
              (b.rho * std::cos(a.alpha) - a.rho * std::cos(b.alpha)) / det);
}

// Range along the beam at `bearing` to the line, if the beam meets it ahead.
std::optional<double> range_to_line(const Line& l, double bearing) {
  const double c = std::cos(bearing - l.alpha);
  if (c < 1e-6) return std::nullopt;
  return l.rho / c;
}

int beam_of(const ScanPoints& scan, double bearing) {
  if (scan.beams.empty() || scan.angle_increment <= 0) return -1;
  return static_cast<int>(std::lround((bearing - scan.beams.front().bearing) / scan.angle_increment));
}

}  // namespace

EndpointStats detect_endpoints(const ScanPoints& scan, std::vector<msgs::wall_observation_t>& walls,
                               const EndpointOptions& o) {
  EndpointStats stats;
  const int n = static_cast<int>(walls.size());
  // Corners first: both walls' ends meet at the lines' intersection.
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Line a{walls[i].rho, walls[i].alpha}, b{walls[j].rho, walls[j].alpha};
      if (std::abs(std::sin(a.alpha - b.alpha)) < std::sin(o.corner_min_angle)) continue;
      const auto x = intersect(a, b);
      if (!x) continue;
      for (int ea = 0; ea < 2; ++ea)
        for (int eb = 0; eb < 2; ++eb) {
          if (walls[i].end_real[ea] || walls[j].end_real[eb]) continue;
          if ((end_point(walls[i], ea) - *x).norm() > o.corner_distance ||
              (end_point(walls[j], eb) - *x).norm() > o.corner_distance)
            continue;
          const double bearing = std::atan2(x->y(), x->x());
          const double var = std::pow(o.bearing_noise, 2) + std::pow(0.03 / std::max(0.5, x->norm()), 2);
          for (auto [w, e, other] : {std::tuple{i, ea, j}, std::tuple{j, eb, i}}) {
            walls[w].end_real[e] = 1;
            walls[w].end_kind[e] = msgs::wall_observation_t::END_CORNER;
            walls[w].end_bearing[e] = bearing;
            walls[w].end_var[e] = var;
            walls[w].corner_with[e] = other;
            set_end_point(walls[w], e, *x);
          }
          ++stats.corners;
        }
    }
  // Then each remaining end by what the beams just past it see.
  for (auto& w : walls) {
    const Line line{w.rho, w.alpha};
    for (int e = 0; e < 2; ++e) {
      if (w.end_real[e]) continue;
      w.end_kind[e] = msgs::wall_observation_t::END_OPEN;
      const Vec2 end = end_point(w, e);
      const double bearing = std::atan2(end.y(), end.x());
      w.end_bearing[e] = bearing;
      const int k = beam_of(scan, bearing);
      const int dir = e == 0 ? -1 : 1;
      const double incidence = std::acos(std::min(1.0, std::abs(std::cos(bearing - line.alpha))));
      const bool far = end.norm() > o.max_range_fraction * scan.range_max;
      if (k < 0 || k >= scan.size() || far || incidence > o.max_incidence) {
        ++stats.open_ends;
        continue;
      }
      // The first usable beam past the end.
      int j = k + dir, skipped = 0;
      while (j >= 0 && j < scan.size() && !scan.beams[static_cast<std::size_t>(j)].valid &&
             !scan.beams[static_cast<std::size_t>(j)].no_return && skipped < o.skip_invalid) {
        j += dir;
        ++skipped;
      }
      if (j < 0 || j >= scan.size()) {  // the scan's edge
        ++stats.open_ends;
        continue;
      }
      const ScanPoint& past = scan.beams[static_cast<std::size_t>(j)];
      bool free_end = false;
      if (past.no_return) {
        free_end = true;
      } else if (past.valid) {
        const auto expected = range_to_line(line, past.bearing);
        free_end = !expected || past.range > *expected + o.depth_jump;
      }
      const double height = scan.beams[static_cast<std::size_t>(k)].height;
      if (scan.beams[static_cast<std::size_t>(k)].valid &&
          (height > o.max_end_height || height < -scan.laser_height))
        free_end = false;  // the scan plane may be leaving the wall vertically
      if (!free_end) {  // occluded, or the wall goes on unassigned
        ++stats.open_ends;
        continue;
      }
      // The end lies between the last beam on the wall and the first past it.
      const double step = std::abs(past.bearing - scan.beams[static_cast<std::size_t>(k)].bearing);
      w.end_real[e] = 1;
      w.end_kind[e] = msgs::wall_observation_t::END_FREE;
      w.end_bearing[e] = bearing + dir * step / 2;
      w.end_var[e] = step * step / 12 + o.bearing_noise * o.bearing_noise;
      if (const auto r = range_to_line(line, w.end_bearing[e]))
        set_end_point(w, e, *r * Vec2(std::cos(w.end_bearing[e]), std::sin(w.end_bearing[e])));
      ++stats.free_ends;
    }
  }
  return stats;
}

}  // namespace wallslam::features
