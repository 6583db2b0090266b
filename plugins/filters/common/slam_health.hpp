#pragma once
// What the SLAM filter says about itself, so that a run that did not do
// SLAM does not pass for one: the scans whose walls (or landmarks) updated
// the pose, the stretches where the pose was too uncertain to trust a
// single match (said once, when the first begins), innovations whose
// statistics do not fit the noise settings, and a failure when the walls
// updated the pose in so few scans that the trajectory is dead reckoning.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "wall_slam.hpp"
#include "wallslam/metrics.hpp"

namespace wallslam::filters {

struct SlamHealthOptions {
  // The run fails when fewer than this share of its scans updated the pose
  // (0: never); runs shorter than `min_scans` are not judged. One in ten:
  // the real-log harness's runs localise 16 % of their scans and more, a
  // logged odometry under the coarse profile's variances 2-5 %.
  double min_localised_share = 0.10;
  int min_scans = 50;
  // Mean NIS of the wall updates (2 when the covariances fit) outside
  // [nis_low, nis_high] over at least `min_nis_updates` updates is a fault.
  double nis_low = 0.5;
  double nis_high = 8.0;
  int min_nis_updates = 50;
};

// One scan as the filter left it.
struct ScanOutcome {
  int64_t utime = 0;
  bool localised = false;     // at least one measurement update was applied
  bool relocalising = false;  // WallSlam::relocalising() after the scan
  double position_sigma = 0;  // m
};

class SlamHealth {
 public:
  explicit SlamHealth(SlamHealthOptions options = {}) : options_(options) {}

  // The fault message the first time the pose becomes too uncertain to
  // trust a single match; nullopt otherwise.
  std::optional<std::string> after_scan(const ScanOutcome& scan, double relocalise_sigma);

  // What the guards did in this scan, as (kind, message) faults, each new
  // divergence ("diverged") and each time the relocalisation's patience ran
  // out ("relocalise_gave_up") said once. Call after after_scan().
  std::vector<std::pair<std::string, std::string>> guard_faults(const ScanOutcome& scan, const WallSlamStats& stats,
                                                                const WallSlamOptions& options);

  int64_t localised_scans() const { return localised_; }
  int64_t relocalising_scans() const { return relocalising_; }
  int64_t relocalising_episodes() const { return episodes_; }
  // Seconds of input from the first scan to `utime`.
  double seconds_since_start(int64_t utime) const { return first_utime_ < 0 ? 0.0 : (utime - first_utime_) * 1e-6; }

  // Counters, faults and (when the walls hardly ever updated the pose) the
  // failure of the run.
  void report(const WallSlamStats& stats, std::size_t map_walls, core::NodeMetrics& metrics) const;
  // The failure reason, or "" when the run did SLAM.
  std::string failure(const WallSlamStats& stats, std::size_t map_walls) const;
  // The NIS fault message, or "" when the innovations fit (or are too few).
  std::string nis_fault(const WallSlamStats& stats) const;

 private:
  SlamHealthOptions options_;
  int64_t first_utime_ = -1;
  int64_t scans_ = 0, localised_ = 0, relocalising_ = 0, episodes_ = 0;
  bool was_relocalising_ = false;
  int64_t divergences_said_ = 0, given_up_said_ = 0;
};

}  // namespace wallslam::filters
