#pragma once
// What reading a log found and what the import repaired, as JSON (for the
// run's report file) and as one paragraph a user can read.

#include <map>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace wallslam::carmen {

struct RepairReport {
  std::string file;
  std::string format;                    // "CARMEN" or "DP-SLAM"

  // Records the reader returned: odometry readings plus scans.
  int records = 0;
  int scans = 0;
  std::map<std::string, int> scans_by_type;
  int odometry = 0;                      // odometry records (before superseding)
  int odometry_events = 0;               // odometry events written, those at scans included
  int params = 0;
  std::map<std::string, int> unknown_records;  // skipped types -> count

  // Time defects (time_repair.hpp); each such record got a repaired time.
  int missing_times = 0;
  int zero_times = 0;
  int rounded_times = 0;
  int rounded_runs = 0;
  int duplicated_times = 0;
  int backwards_times = 0;
  int outlier_times = 0;
  int spread_times = 0;                  // timed evenly between two anchors
  int stepped_times = 0;                 // stepped at the period beyond the anchors
  int usable_scan_times = 0;

  // Odometry records that are not readings (reset_odometry_rule.hpp), and
  // readings replaced by the odometry pose of the scan written at the same
  // instant right after them (carmen_timeline.hpp).
  int reset_odometry_dropped = 0;
  int superseded_odometry = 0;

  long no_return_ranges = 0;             // +inf
  long bad_ranges = 0;                   // NaN
  double saturation_limit = 0;           // m: a saturation pile-up found (range_saturation.hpp); 0: none
  long saturated_ranges = 0;             // readings at or above it, made no return

  int scans_with_reference = 0;
  int reference_equals_odometry = 0;     // scans whose reference pose is their odometry pose

  bool truncated = false;
  std::string truncation;                // where and why

  bool record_order = false;
  double rate_hz = 0;                    // record order only
  double nominal_period = 0;             // s
  double duration = 0;                   // s, first to last record

  std::string mode() const;              // "log times" or "record order at 5 Hz"
  nlohmann::json to_json() const;
  std::string summary() const;
};

}  // namespace wallslam::carmen
