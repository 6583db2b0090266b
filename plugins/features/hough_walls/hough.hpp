#pragma once
// The range-weighted Hough transform (paper §III, after Forsberg et al.):
// every point votes in (alpha, rho) with weight = its range, so a wall's
// votes grow with its length, not with its point count (points thin out like
// 1/r at a fixed angular step). A coarse pass finds the region of the single
// strongest line while the accumulator fills (no search of the accumulator
// afterwards); a fine pass around it finds the line. A windowed variant
// searches only near an expected line (tracked and map walls).

#include <optional>
#include <vector>

#include "line_fit.hpp"
#include "scan_points.hpp"

namespace wallslam::features {

struct HoughOptions {
  double coarse_alpha = 0.13962634015954636;  // rad (8 deg)
  int coarse_rho_bins = 32;  // over [0, rho_max] (and as many for negative distances)
  double fine_alpha = 0.017453292519943295;   // rad (1 deg)
  int fine_rho_bins = 256;
  double rho_max = 40;                        // m
};

struct HoughPeak {
  Line line;
  double votes = 0;
};

class RangeWeightedHough {
 public:
  explicit RangeWeightedHough(HoughOptions options = {});

  // The strongest line through the points (indices into scan.beams).
  std::optional<HoughPeak> strongest(const ScanPoints& scan, const std::vector<int>& points);
  // The strongest line within alpha_window / rho_window of `expected`.
  std::optional<HoughPeak> strongest_near(const ScanPoints& scan, const std::vector<int>& points,
                                          const Line& expected, double alpha_window, double rho_window);
  const HoughOptions& options() const { return options_; }

 private:
  std::optional<HoughPeak> fine_pass(const ScanPoints& scan, const std::vector<int>& points, double alpha_center,
                                     double alpha_half, double rho_lo, double rho_hi);

  // A point's coordinates and vote, side by side: the passes read them once
  // per angle, and a whole ScanPoint is twelve times their size.
  struct Voter {
    double x, y;
    float weight;
  };
  const std::vector<Voter>& gather(const ScanPoints& scan, const std::vector<int>& points);

  HoughOptions options_;
  int coarse_alphas_;
  std::vector<double> coarse_cos_, coarse_sin_;
  std::vector<float> accumulator_;
  std::vector<int> near_;
  std::vector<Voter> voters_;
};

}  // namespace wallslam::features
