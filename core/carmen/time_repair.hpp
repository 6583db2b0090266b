#pragma once
// The one rule that gives every record of a log a time (README "Times").
//
// A raw time is usable when it is finite, at least 1 ms (0 and denormal
// garbage are not times), printed to 1 s or finer (csail's "1.13486e+09" is
// rounded to 10^4 s), strictly later than the last usable time kept, and
// not an outlier: a jump of more than 10 nominal periods after the last kept
// time (or a first time) that one of the next 8 timed records undercuts by
// more than 10 periods is a stray value, not the clock.
//
// Records between two usable anchors get times spread evenly between them;
// records before the first or after the last anchor are stepped at the
// nominal period, the median gap between consecutive usable times.
//
// When fewer than half the scans have usable times (orebro, DP-SLAM), when
// nothing has one, or when a rate is forced, times come from record order
// alone: scan k at k / rate (one period later when records precede the
// first scan), the records between two scans spread evenly between them,
// default 5 Hz.
//
// Times are seconds since the first record.

#include <optional>
#include <vector>

#include "carmen_records.hpp"

namespace wallslam::carmen {

struct RawStamp {
  double time = kNoTime;        // s, as written
  double resolution = kNoTime;  // place value of its last printed digit
  bool is_scan = false;
};

enum class TimeDefect { none, missing, zero, rounded, duplicated, backwards, outlier };
const char* to_string(TimeDefect defect);

struct TimeRepairOptions {
  std::optional<double> rate_hz;  // forces times from record order at this rate
  double default_rate_hz = 5.0;   // record-order rate when the log's times are unusable
};

struct RepairedTimes {
  std::vector<double> seconds;     // per record, since the first, strictly increasing
  std::vector<TimeDefect> defects; // per record; none = its own time is used
  bool record_order = false;       // times from order alone
  double rate_hz = 0;              // record order: scans per second
  double nominal_period = 0;       // s
  int usable_scans = 0;            // scans whose raw time is used (or would be)
  int rounded_runs = 0;            // runs of records sharing one rounded time
  int spread = 0;                  // records timed between two anchors
  int stepped = 0;                 // records stepped at the period beyond the anchors
};

RepairedTimes repair_times(const std::vector<RawStamp>& stamps, const TimeRepairOptions& options = {});

}  // namespace wallslam::carmen
