#include "slam_health.hpp"

#include <cstdio>

namespace wallslam::filters {

std::optional<std::string> SlamHealth::after_scan(const ScanOutcome& scan, double relocalise_sigma) {
  if (first_utime_ < 0) first_utime_ = scan.utime;
  ++scans_;
  if (scan.localised) ++localised_;
  if (!scan.relocalising) {
    was_relocalising_ = false;
    return std::nullopt;
  }
  ++relocalising_;
  if (was_relocalising_) return std::nullopt;
  was_relocalising_ = true;
  if (episodes_++ > 0) return std::nullopt;
  char why[80];
  if (scan.position_sigma > relocalise_sigma)
    std::snprintf(why, sizeof why, " > relocalise_sigma %.2f m", relocalise_sigma);
  else
    std::snprintf(why, sizeof why, " since the filter diverged");
  char text[480];
  std::snprintf(text, sizeof text,
                "lost track at %.1f s (scan %lld): position sigma %.2f m%s; new walls held back and "
                "single-direction matches ignored, dead reckoning until two walls at an angle pin the pose (for "
                "relocalise_patience_s at most)",
                (scan.utime - first_utime_) * 1e-6, static_cast<long long>(scans_), scan.position_sigma, why);
  return std::string(text);
}

std::vector<std::pair<std::string, std::string>> SlamHealth::guard_faults(const ScanOutcome& scan,
                                                                        const WallSlamStats& stats,
                                                                        const WallSlamOptions& options) {
  std::vector<std::pair<std::string, std::string>> faults;
  char text[300];
  if (stats.divergences > divergences_said_) {
    divergences_said_ = stats.divergences;
    std::snprintf(text, sizeof text,
                  "at %.1f s of input no proposed map wall fitted in %d scans in a row: lost track; re-localising "
                  "against the map (position sigma now %.2f m)",
                  seconds_since_start(scan.utime), options.diverged_scans, scan.position_sigma);
    faults.emplace_back("diverged", text);
  }
  if (stats.relocalise_given_up > given_up_said_) {
    given_up_said_ = stats.relocalise_given_up;
    std::snprintf(text, sizeof text,
                  "nothing in the map pinned the pose for %.0f s (to %.1f s of input; position sigma %.2f m): mapping "
                  "goes on from the uncertain pose",
                  options.relocalise_patience_s, seconds_since_start(scan.utime), scan.position_sigma);
    faults.emplace_back("relocalise_gave_up", text);
  }
  return faults;
}

std::string SlamHealth::failure(const WallSlamStats& stats, std::size_t map_walls) const {
  if (options_.min_localised_share <= 0 || scans_ < options_.min_scans) return "";
  const double share = static_cast<double>(localised_) / static_cast<double>(scans_);
  if (share >= options_.min_localised_share) return "";
  char nis[32] = "-";
  if (stats.wall_updates > 0)
    std::snprintf(nis, sizeof nis, "%.2f", stats.wall_nis_sum / static_cast<double>(stats.wall_updates));
  char text[600];
  std::snprintf(text, sizeof text,
                "measurements updated the pose in %lld of %lld scans (%.1f %%, under min_localised_share %.0f %%): the "
                "trajectory is dead reckoning. The map holds %zu walls; %lld new walls were held back while the pose "
                "was uncertain (%lld scans over relocalise_sigma); %lld observations matched nothing; mean NIS %s",
                static_cast<long long>(localised_), static_cast<long long>(scans_), 100 * share,
                100 * options_.min_localised_share, map_walls, static_cast<long long>(stats.walls_held_back),
                static_cast<long long>(relocalising_), static_cast<long long>(stats.skipped), nis);
  std::string reason = text;
  if (2 * relocalising_ > scans_)
    reason += "; the pose was that uncertain in most scans: the dead-reckoning variances may be larger than this "
              "log's odometry needs";
  return reason;
}

std::string SlamHealth::nis_fault(const WallSlamStats& stats) const {
  if (stats.wall_updates < options_.min_nis_updates) return "";
  const double mean = stats.wall_nis_sum / static_cast<double>(stats.wall_updates);
  const char* what = nullptr;
  if (mean < options_.nis_low)
    what = "the filter is less certain than its innovations say: the motion (dead-reckoning) or wall noise is set "
           "larger than this log's";
  else if (mean > options_.nis_high)
    what = "the filter is more certain than its innovations say: the motion (dead-reckoning) or wall noise is set "
           "smaller than this log's";
  if (!what) return "";
  char text[400];
  std::snprintf(text, sizeof text, "mean NIS of %lld wall updates %.2f (2 when the noise settings fit): %s",
                static_cast<long long>(stats.wall_updates), mean, what);
  return text;
}

void SlamHealth::report(const WallSlamStats& stats, std::size_t map_walls, core::NodeMetrics& metrics) const {
  metrics.count("localised_scans", localised_);
  metrics.count("relocalising_scans", relocalising_);
  metrics.count("relocalising_episodes", episodes_);
  if (const std::string nis = nis_fault(stats); !nis.empty()) metrics.fault("nis", nis);
  if (const std::string why = failure(stats, map_walls); !why.empty()) metrics.failed(why);
}

}  // namespace wallslam::filters
