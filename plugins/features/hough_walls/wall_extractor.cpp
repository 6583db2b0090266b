#include "wall_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/polygon.hpp"

namespace wallslam::features {

using geometry::Pose2;

Line transform_line(const Line& l, const Pose2& pose) {
  const double alpha = l.alpha + pose.theta;
  const Vec2 n(std::cos(alpha), std::sin(alpha));
  return Line::normalized(l.rho + n.dot(pose.position()), alpha);
}

WallExtractor::WallExtractor(ExtractorOptions options) : options_(options), hough_(options.hough) {}

void WallExtractor::take(const WallSegment& s) {
  for (int b : s.beams) taken_[static_cast<std::size_t>(b)] = 1;
}

bool WallExtractor::passes_new_wall_tests(const ScanPoints& scan, const WallSegment& s) const {
  if (s.length < options_.min_length || static_cast<int>(s.beams.size()) < options_.min_points ||
      s.h_fit.residual_std > options_.max_residual || s.fill < options_.min_fill)
    return false;
  // Points at or below the ground under the robot: the laser plane is
  // hitting the ground.
  const double ground = -(scan.laser_height - options_.ground_margin);
  int low = 0;
  for (int b : s.beams) low += scan.beams[static_cast<std::size_t>(b)].height < ground;
  return low < 0.8 * static_cast<double>(s.beams.size());
}

std::optional<WallFeature> WallExtractor::search_near(const ScanPoints& scan, const Line& expected, int first_beam,
                                                      int last_beam, double rho_window, double alpha_window) {
  const int n = scan.size();
  // In 64 bits: a beam index and the margin may each be near INT_MAX.
  const long long margin = options_.window_margin;
  const int b0 = static_cast<int>(std::max<long long>(0, std::min(first_beam, last_beam) - margin));
  const int b1 = static_cast<int>(std::min<long long>(n - 1, std::max(first_beam, last_beam) + margin));
  std::vector<int> candidates;
  const Vec2 normal = expected.normal();
  for (int b = b0; b <= b1; ++b) {
    const ScanPoint& p = scan.beams[static_cast<std::size_t>(b)];
    if (!p.valid || taken_[static_cast<std::size_t>(b)]) continue;
    if (std::abs(normal.dot(p.h) - expected.rho) <= rho_window + options_.segment.inlier_distance)
      candidates.push_back(b);
  }
  if (static_cast<int>(candidates.size()) < options_.min_observed_points) return std::nullopt;
  const auto peak = hough_.strongest_near(scan, candidates, expected, alpha_window, rho_window);
  if (!peak) return std::nullopt;
  auto seg = extract_segment(scan, candidates, peak->line, options_.segment);
  if (!seg || static_cast<int>(seg->beams.size()) < options_.min_observed_points ||
      seg->length < options_.min_observed_length || seg->h_fit.residual_std > options_.max_observed_residual)
    return std::nullopt;
  WallFeature f;
  f.segment = std::move(*seg);
  return f;
}

std::vector<WallExtractor::Expected> WallExtractor::imaginary_scan(const ScanPoints& scan, const Vec2& laser_offset,
                                                                   const Prior& prior) const {
  // Walls in the horizontal frame of this scan.
  const Pose2 laser = prior.pose.compose({laser_offset.x(), laser_offset.y(), 0});
  struct Local {
    int map_id;
    geometry::Segment seg;
  };
  std::vector<Local> walls;
  for (const auto& w : prior.walls) walls.push_back({w.id, {laser.inverse_transform(w.p0), laser.inverse_transform(w.p1)}});
  // For each beam, the nearest wall along it; each wall is tried only on the
  // beams between its ends' bearings.
  const int n = scan.size();
  std::vector<int> nearest(static_cast<std::size_t>(n), -1);
  std::vector<double> best(static_cast<std::size_t>(n), scan.range_max > 0 ? scan.range_max : 1e9);
  const double b0 = n ? scan.beams.front().bearing : 0, step = scan.angle_increment;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Vec2 qa = scan.raw_from_h * walls[k].seg.a, qb = scan.raw_from_h * walls[k].seg.b;
    if (qa.x() <= 0 && qb.x() <= 0 && std::abs(qa.y()) + std::abs(qb.y()) < 1e-9) continue;
    double lo = std::atan2(qa.y(), qa.x()), hi = std::atan2(qb.y(), qb.x());
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo > geometry::kPi) {  // the wall wraps behind the laser
      lo = -geometry::kPi;
      hi = geometry::kPi;
    }
    const int first = std::max(0, static_cast<int>(std::floor((lo - b0) / step)));
    const int last = std::min(n - 1, static_cast<int>(std::ceil((hi - b0) / step)));
    for (int b = first; b <= last; ++b) {
      const std::size_t ub = static_cast<std::size_t>(b);
      if (auto t = geometry::ray_segment({0, 0}, scan.beams[ub].dir_h, walls[k].seg, best[ub])) {
        best[ub] = *t;
        nearest[ub] = static_cast<int>(k);
      }
    }
  }
  // Each wall's first and last beam and how many it is nearest on, in one
  // pass over the beams.
  struct Seen {
    int first = -1, last = -1, count = 0;
  };
  std::vector<Seen> seen(walls.size());
  for (int b = 0; b < n; ++b)
    if (const int k = nearest[static_cast<std::size_t>(b)]; k >= 0) {
      Seen& s = seen[static_cast<std::size_t>(k)];
      if (s.first < 0) s.first = b;
      s.last = b;
      ++s.count;
    }
  std::vector<Expected> out;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const auto [first, last, count] = seen[k];
    if (count < options_.min_observed_points) continue;
    const Vec2 a = walls[k].seg.a, c = walls[k].seg.b;
    const Vec2 d = c - a;
    const Vec2 normal(-d.y(), d.x());
    const Line line = Line::normalized(normal.normalized().dot(a), std::atan2(normal.y(), normal.x()));
    out.push_back({walls[k].map_id, line, first, last});
  }
  return out;
}

bool WallExtractor::stable_in_world(const Track& t) const {
  // Seen in consecutive scans while the robot moved, and staying put in the
  // world meanwhile: the ground seen on a slope moves with the robot and
  // with every change of pitch.
  const std::size_t k = static_cast<std::size_t>(options_.confirm_scans);
  if (t.world.size() < k || t.missed > 0) return false;
  // Every sighting must look like a wall (dense, straight, long, not ground).
  for (char ok : t.passed)
    if (!ok) return false;
  const auto& from = t.from;
  const double travelled = (from.back().position() - from.front().position()).norm();
  const double turned = std::abs(geometry::angle_diff(from.back().theta, from.front().theta));
  if (travelled < options_.confirm_motion && turned < 0.1) return false;
  // Distances measured from where the robot is now, not from the origin of
  // the odometry frame: far from it, the noise of each sighting's angle
  // would swamp the distance.
  const Vec2 here = from.back().position();
  double rho_min = 1e300, rho_max = -1e300, a_min = 1e300, a_max = -1e300;
  for (const Line& l : t.world) {
    const double da = geometry::angle_diff(l.alpha, t.world.back().alpha);
    const double rho = l.rho - l.normal().dot(here);
    rho_min = std::min(rho_min, rho);
    rho_max = std::max(rho_max, rho);
    a_min = std::min(a_min, da);
    a_max = std::max(a_max, da);
  }
  return rho_max - rho_min <= options_.confirm_rho + options_.confirm_rho_per_m * travelled &&
         a_max - a_min <= options_.confirm_alpha;
}

// Whether every beam between two pieces of a line sees something in front
// of the line (or nothing usable): then the pieces are one wall, partly hidden.
static bool occluded_between(const ScanPoints& scan, const WallSegment& a, const WallSegment& b) {
  const int lo = std::min(a.beams.back(), b.beams.back()) == a.beams.back() ? a.beams.back() : b.beams.back();
  const int hi = lo == a.beams.back() ? b.beams.front() : a.beams.front();
  if (hi <= lo) return true;  // overlapping or adjacent
  const Line& line = a.h_fit.line;
  const Vec2 n = line.normal();
  for (int k = lo + 1; k < hi; ++k) {
    const ScanPoint& p = scan.beams[static_cast<std::size_t>(k)];
    if (p.no_return) return false;
    if (!p.valid) continue;
    const double along_beam = n.dot(p.dir_h);
    if (along_beam <= 1e-6) continue;
    const double to_line = line.rho / along_beam;
    if (p.h.norm() > to_line - 0.1) return false;  // on or beyond the line: a real gap
  }
  return true;
}

void WallExtractor::merge_duplicates(const ScanPoints& scan, std::vector<WallFeature>& found,
                                     std::vector<std::size_t>& track_of, std::vector<Track>& next) const {
  std::vector<char> dropped(found.size(), 0);
  for (std::size_t i = 0; i < found.size(); ++i)
    for (std::size_t j = i + 1; j < found.size(); ++j) {
      if (dropped[i] || dropped[j]) continue;
      const Line& a = found[i].segment.h_fit.line;
      const Line& b = found[j].segment.h_fit.line;
      if (std::abs(a.rho - b.rho) > options_.merge_rho ||
          std::abs(geometry::angle_diff(a.alpha, b.alpha)) > options_.merge_alpha)
        continue;
      if (found[i].map_id >= 0 && found[j].map_id >= 0 && found[i].map_id != found[j].map_id) continue;
      if (!occluded_between(scan, found[i].segment, found[j].segment)) continue;
      // Keep the one the map knows, else the older track; it takes the other's points.
      const bool keep_i = found[i].map_id >= 0 || (found[j].map_id < 0 && found[i].track_id < found[j].track_id);
      const std::size_t k = keep_i ? i : j, d = keep_i ? j : i;
      found[k].segment = merge_segments(scan, found[k].segment, found[d].segment, options_.segment);
      next[track_of[k]].line = found[k].segment.h_fit.line;
      next[track_of[k]].first_beam = found[k].segment.beams.front();
      next[track_of[k]].last_beam = found[k].segment.beams.back();
      dropped[d] = 1;
    }
  std::vector<WallFeature> kept;
  std::vector<char> drop_track(next.size(), 0);
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (dropped[i]) drop_track[track_of[i]] = 1;
    else kept.push_back(std::move(found[i]));
  }
  std::vector<Track> tracks;
  for (std::size_t i = 0; i < next.size(); ++i)
    if (!drop_track[i]) tracks.push_back(std::move(next[i]));
  found = std::move(kept);
  next = std::move(tracks);
  track_of.clear();
}

std::vector<WallFeature> WallExtractor::extract(const ScanPoints& scan, const Pose2& motion, const Vec2& laser_offset,
                                                const Prior* prior) {
  const int n = scan.size();
  taken_.assign(static_cast<std::size_t>(n), 0);
  for (int b = 0; b < n; ++b) {
    const ScanPoint& p = scan.beams[static_cast<std::size_t>(b)];
    if (p.valid && p.range < options_.min_range) taken_[static_cast<std::size_t>(b)] = 1;
  }
  // Where the previous horizontal frame is, seen from this one.
  const Pose2 prev_in_cur = motion.compose({laser_offset.x(), laser_offset.y(), 0})
                                .inverse()
                                .compose({last_offset_.x(), last_offset_.y(), 0});
  if (first_) odometry_ = {};
  else odometry_ = odometry_.compose(motion);
  const Pose2 frame = odometry_.compose({laser_offset.x(), laser_offset.y(), 0});

  std::vector<WallFeature> found;
  std::vector<Track> next;
  std::vector<std::size_t> track_of;  // found[i]'s track in `next`
  auto keep = [&](WallFeature& f, Track t) {
    take(f.segment);
    t.line = f.segment.h_fit.line;
    t.first_beam = f.segment.beams.front();
    t.last_beam = f.segment.beams.back();
    ++t.seen;
    t.world.push_back(transform_line(t.line, frame));
    t.from.push_back(odometry_);
    t.passed.push_back(passes_new_wall_tests(scan, f.segment));
    if (t.world.size() > static_cast<std::size_t>(std::max(options_.confirm_window, options_.confirm_scans))) {
      t.world.erase(t.world.begin());
      t.from.erase(t.from.begin());
      t.passed.erase(t.passed.begin());
    }
    f.track_id = t.id;
    f.map_id = t.map_id;
    f.new_wall = t.map_id < 0 && stable_in_world(t);
    t.missed = 0;
    track_of.push_back(next.size());
    next.push_back(std::move(t));
    found.push_back(std::move(f));
  };

  // 1. Tracked walls, moved by the predicted motion (taken from tracks_,
  // which `next` replaces).
  for (Track& t : tracks_) {
    const Line expected = transform_line(t.line, prev_in_cur);
    auto f = search_near(scan, expected, t.first_beam, t.last_beam, options_.track_rho_window,
                         options_.track_alpha_window);
    if (f) {
      f->origin = Origin::Tracked;
      keep(*f, std::move(t));
    } else if (++t.missed <= options_.max_missed) {
      t.line = expected;  // carried forward unseen; confirmation starts over
      t.world.clear();
      t.from.clear();
      t.passed.clear();
      t.seen = 0;
      next.push_back(std::move(t));
    }
  }

  // 2. Map walls from the imaginary scan of the prior.
  if (prior) {
    const double sx = std::sqrt(std::max(0.0, prior->cov(0, 0) + prior->cov(1, 1)));
    const double st = std::sqrt(std::max(0.0, prior->cov(2, 2)));
    for (const Expected& e : imaginary_scan(scan, laser_offset, *prior)) {
      const double rho_window = options_.map_rho_window + 3 * (sx + e.line.rho * st);
      const double alpha_window = options_.map_alpha_window + 3 * st;
      // Already tracked: a tracked wall on this line is this map wall.
      bool claimed = false;
      for (std::size_t i = 0; i < found.size(); ++i) {
        const Line& l = found[i].segment.h_fit.line;
        const bool close = std::abs(l.rho - e.line.rho) < rho_window &&
                           std::abs(geometry::angle_diff(l.alpha, e.line.alpha)) < alpha_window &&
                           found[i].segment.beams.back() >= e.first_beam - options_.window_margin &&
                           found[i].segment.beams.front() <= e.last_beam + options_.window_margin;
        if (found[i].map_id == e.map_id && !close) {
          // The track has wandered off its map wall.
          found[i].map_id = -1;
          next[track_of[i]].map_id = -1;
          continue;
        }
        if (close && (found[i].map_id == e.map_id || found[i].map_id < 0)) {
          found[i].map_id = e.map_id;
          found[i].new_wall = false;
          next[track_of[i]].map_id = e.map_id;
          claimed = true;
          break;
        }
      }
      if (claimed) continue;
      auto f = search_near(scan, e.line, e.first_beam, e.last_beam, rho_window, alpha_window);
      if (!f) continue;
      f->origin = Origin::Map;
      Track t(next_track_++);
      t.map_id = e.map_id;
      keep(*f, std::move(t));
    }
  }

  // 3. One new wall: the single strongest line of the points left. A
  // strongest line that fails the tests (a row of posts, clutter) gives its
  // points up, so that it cannot hide a real wall scan after scan.
  if (options_.new_walls) {
    available_.clear();
    for (int b = 0; b < n; ++b)
      if (scan.beams[static_cast<std::size_t>(b)].valid && !taken_[static_cast<std::size_t>(b)]) available_.push_back(b);
    for (int attempt = 0; attempt < options_.new_wall_attempts; ++attempt) {
      if (static_cast<int>(available_.size()) < options_.min_points) break;
      const auto peak = hough_.strongest(scan, available_);
      if (!peak) break;
      auto seg = extract_segment(scan, available_, peak->line, options_.segment);
      if (seg && passes_new_wall_tests(scan, *seg)) {
        WallFeature f;
        f.segment = std::move(*seg);
        f.origin = Origin::New;
        keep(f, Track(next_track_++));
        break;
      }
      const Vec2 normal = peak->line.normal();
      std::erase_if(available_, [&](int b) {
        return std::abs(normal.dot(scan.beams[static_cast<std::size_t>(b)].h) - peak->line.rho) <=
               options_.segment.inlier_distance;
      });
    }
  }
  merge_duplicates(scan, found, track_of, next);
  tracks_ = std::move(next);
  last_offset_ = laser_offset;
  first_ = false;
  return found;
}

}  // namespace wallslam::features
