#include "hough.hpp"

#include <algorithm>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::features {

RangeWeightedHough::RangeWeightedHough(HoughOptions options) : options_(options) {
  // Normal angles over half a turn with signed distances: every point votes
  // once per angle.
  coarse_alphas_ = std::max(2, static_cast<int>(std::lround(geometry::kPi / options_.coarse_alpha)));
  for (int a = 0; a < coarse_alphas_; ++a) {
    const double alpha = (a + 0.5) * geometry::kPi / coarse_alphas_;
    coarse_cos_.push_back(std::cos(alpha));
    coarse_sin_.push_back(std::sin(alpha));
  }
}

const std::vector<RangeWeightedHough::Voter>& RangeWeightedHough::gather(const ScanPoints& scan,
                                                                           const std::vector<int>& points) {
  voters_.clear();
  for (int idx : points) {
    const ScanPoint& p = scan.beams[static_cast<std::size_t>(idx)];
    voters_.push_back({p.h.x(), p.h.y(), static_cast<float>(p.weight)});
  }
  return voters_;
}

std::optional<HoughPeak> RangeWeightedHough::strongest(const ScanPoints& scan, const std::vector<int>& points) {
  if (points.size() < 2) return std::nullopt;
  const int half = options_.coarse_rho_bins;  // bins on each side of zero
  const int nr = 2 * half;
  const double rho_scale = half / options_.rho_max;
  accumulator_.assign(static_cast<std::size_t>(coarse_alphas_) * nr, 0.0f);
  // The maximum is over pairs of neighbouring distance bins, so that a wall
  // straddling a bin boundary is not split in two.
  float best = 0;
  int best_a = -1, best_r = -1;
  for (const Voter& v : gather(scan, points)) {
    const float w = v.weight;
    const double x = v.x, y = v.y;
    for (int a = 0; a < coarse_alphas_; ++a) {
      const double shifted = (x * coarse_cos_[a] + y * coarse_sin_[a]) * rho_scale + half;
      if (shifted < 0) continue;
      const int r = static_cast<int>(shifted);
      if (r >= nr) continue;
      float* row = &accumulator_[static_cast<std::size_t>(a) * nr];
      const float cell = (row[r] += w);
      const float below = r > 0 ? cell + row[r - 1] : cell;
      const float above = r + 1 < nr ? cell + row[r + 1] : cell;
      if (below > best) {  // the single maximum, tracked while filling
        best = below;
        best_a = a;
        best_r = r - 1;
      }
      if (above > best) {
        best = above;
        best_a = a;
        best_r = r;
      }
    }
  }
  if (best_a < 0) return std::nullopt;
  const double bin = options_.rho_max / half;
  double alpha = (best_a + 0.5) * geometry::kPi / coarse_alphas_;
  double lo = (best_r - half - 0.5) * bin, hi = (best_r - half + 2.5) * bin;
  if (lo + hi < 0) {  // the line is on the other side: flip to rho >= 0
    alpha += geometry::kPi;
    std::swap(lo, hi);
    lo = -lo;
    hi = -hi;
  }
  // Only points that can fall into the window at some angle of it.
  const double spread = std::sin(options_.coarse_alpha);
  const double c = std::cos(alpha), s = std::sin(alpha);
  near_.clear();
  for (int idx : points) {
    const ScanPoint& p = scan.beams[static_cast<std::size_t>(idx)];
    const double rho = p.h.x() * c + p.h.y() * s;
    const double slack = p.weight * spread;
    if (rho >= lo - slack && rho <= hi + slack) near_.push_back(idx);
  }
  return fine_pass(scan, near_, alpha, options_.coarse_alpha, std::max(0.0, lo), std::max(0.0, hi));
}

std::optional<HoughPeak> RangeWeightedHough::strongest_near(const ScanPoints& scan, const std::vector<int>& points,
                                                            const Line& expected, double alpha_window,
                                                            double rho_window) {
  if (points.size() < 2) return std::nullopt;
  return fine_pass(scan, points, expected.alpha, alpha_window, std::max(0.0, expected.rho - rho_window),
                   expected.rho + rho_window);
}

std::optional<HoughPeak> RangeWeightedHough::fine_pass(const ScanPoints& scan, const std::vector<int>& points,
                                                       double alpha_center, double alpha_half, double rho_lo,
                                                       double rho_hi) {
  // Windows grown from a lost pose's covariance can be any size: beyond a
  // quarter turn either side every line is in them already, and no wall
  // lies past rho_max.
  alpha_half = std::min(alpha_half, geometry::kPi / 2);
  rho_hi = std::min(rho_hi, options_.rho_max);
  if (!(alpha_half >= 0) || !(rho_hi > rho_lo)) return std::nullopt;
  const double step = options_.fine_alpha;
  const int na = 2 * static_cast<int>(std::ceil(alpha_half / step)) + 1;
  const double rho_bin = options_.rho_max / options_.fine_rho_bins;
  const int nr = std::max(1, static_cast<int>(std::ceil((rho_hi - rho_lo) / rho_bin)));
  accumulator_.assign(static_cast<std::size_t>(na) * nr, 0.0f);
  float best = 0;
  int best_a = -1, best_r = -1;
  const double alpha0 = alpha_center - (na / 2) * step;
  const std::vector<Voter>& voters = gather(scan, points);
  for (int a = 0; a < na; ++a) {
    const double alpha = alpha0 + a * step;
    const double c = std::cos(alpha), s = std::sin(alpha);
    for (const Voter& v : voters) {
      const double rho = v.x * c + v.y * s;
      if (rho < rho_lo || rho >= rho_hi) continue;
      const int r = std::min(nr - 1, static_cast<int>((rho - rho_lo) / rho_bin));
      float& cell = accumulator_[static_cast<std::size_t>(a) * nr + r];
      cell += v.weight;
      if (cell > best) {
        best = cell;
        best_a = a;
        best_r = r;
      }
    }
  }
  if (best_a < 0) return std::nullopt;
  HoughPeak peak;
  peak.line = Line::normalized(rho_lo + (best_r + 0.5) * rho_bin, alpha0 + best_a * step);
  peak.votes = best;
  return peak;
}

}  // namespace wallslam::features
