#include "time_repair.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "wallslam/error.hpp"

namespace wallslam::carmen {

namespace {

constexpr double kMinUsableTime = 1e-3;   // s; below: zero or garbage
constexpr double kMaxResolution = 1.0;    // s; coarser: rounded
constexpr double kOutlierPeriods = 10.0;
constexpr std::size_t kOutlierLookahead = 8;

// What is wrong with a time on its own, before comparing it to others.
TimeDefect intrinsic_defect(const RawStamp& s) {
  if (std::isnan(s.time)) return TimeDefect::missing;
  if (!std::isfinite(s.time) || s.time < kMinUsableTime) return TimeDefect::zero;
  if (!(s.resolution <= kMaxResolution)) return TimeDefect::rounded;
  return TimeDefect::none;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// Median positive gap between consecutive times; 0 when there is none.
double median_positive_gap(const std::vector<double>& times) {
  std::vector<double> gaps;
  for (std::size_t k = 1; k < times.size(); ++k)
    if (times[k] > times[k - 1]) gaps.push_back(times[k] - times[k - 1]);
  return median(std::move(gaps));
}

struct Candidates {
  std::vector<std::size_t> index;  // records whose time is sound on its own
  std::vector<double> time;
};

Candidates sound_times(const std::vector<RawStamp>& stamps, std::vector<TimeDefect>& defects) {
  Candidates c;
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    defects[i] = intrinsic_defect(stamps[i]);
    if (defects[i] != TimeDefect::none) continue;
    c.index.push_back(i);
    c.time.push_back(stamps[i].time);
  }
  return c;
}

// Candidate k jumps ahead (or comes first) and the times right after it
// fall back well below it: a stray value that must not hijack the clock.
bool is_outlier(const Candidates& c, std::size_t k, std::optional<double> last, double period) {
  const double t = c.time[k];
  const double margin = kOutlierPeriods * period;
  if (last && t - *last <= margin) return false;
  const std::size_t end = std::min(c.time.size(), k + 1 + kOutlierLookahead);
  for (std::size_t j = k + 1; j < end; ++j)
    if (c.time[j] < t - margin) return true;
  return false;
}

// Keeps the candidates that are strictly later than the last one kept and
// not outliers; marks the others. Returns the kept (anchor) records.
std::vector<std::size_t> choose_anchors(const Candidates& c, double period, std::vector<TimeDefect>& defects) {
  std::vector<std::size_t> anchors;
  std::optional<double> last;
  for (std::size_t k = 0; k < c.index.size(); ++k) {
    const double t = c.time[k];
    TimeDefect& d = defects[c.index[k]];
    if (last && t == *last) d = TimeDefect::duplicated;
    else if (last && t < *last) d = TimeDefect::backwards;
    else if (is_outlier(c, k, last, period)) d = TimeDefect::outlier;
    else {
      anchors.push_back(c.index[k]);
      last = t;
    }
  }
  return anchors;
}

int count_rounded_runs(const std::vector<RawStamp>& stamps, const std::vector<TimeDefect>& defects) {
  int runs = 0;
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    if (defects[i] != TimeDefect::rounded) continue;
    const bool continues = i > 0 && defects[i - 1] == TimeDefect::rounded && stamps[i - 1].time == stamps[i].time;
    if (!continues) ++runs;
  }
  return runs;
}

// Fills records first+1 .. last-1 evenly between the times of first and last.
void spread_between(std::vector<double>& t, std::size_t first, std::size_t last) {
  const double step = (t[last] - t[first]) / static_cast<double>(last - first);
  for (std::size_t i = first + 1; i < last; ++i) t[i] = t[first] + step * static_cast<double>(i - first);
}

void log_times(const std::vector<RawStamp>& stamps, const std::vector<std::size_t>& anchors, RepairedTimes& out) {
  std::vector<double>& t = out.seconds;
  for (const std::size_t a : anchors) t[a] = stamps[a].time;
  for (std::size_t k = 1; k < anchors.size(); ++k) {
    spread_between(t, anchors[k - 1], anchors[k]);
    out.spread += static_cast<int>(anchors[k] - anchors[k - 1] - 1);
  }
  const std::size_t first = anchors.front(), last = anchors.back();
  for (std::size_t i = 0; i < first; ++i) t[i] = t[first] - out.nominal_period * static_cast<double>(first - i);
  for (std::size_t i = last + 1; i < t.size(); ++i) t[i] = t[last] + out.nominal_period * static_cast<double>(i - last);
  out.stepped = static_cast<int>(first + (t.size() - 1 - last));
}

void order_times(const std::vector<RawStamp>& stamps, RepairedTimes& out) {
  std::vector<double>& t = out.seconds;
  const double period = out.nominal_period;
  std::vector<std::size_t> scans;
  for (std::size_t i = 0; i < stamps.size(); ++i)
    if (stamps[i].is_scan) scans.push_back(i);
  if (scans.empty()) {
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = period * static_cast<double>(i);
    return;
  }
  const double lead = scans.front() > 0 ? 1.0 : 0.0;
  for (std::size_t k = 0; k < scans.size(); ++k) t[scans[k]] = period * (static_cast<double>(k) + lead);
  for (std::size_t i = 0; i < scans.front(); ++i)
    t[i] = period * static_cast<double>(i) / static_cast<double>(scans.front());
  for (std::size_t k = 1; k < scans.size(); ++k) spread_between(t, scans[k - 1], scans[k]);
  const std::size_t last = scans.back(), after = t.size() - 1 - last;
  for (std::size_t i = last + 1; i < t.size(); ++i)
    t[i] = t[last] + period * static_cast<double>(i - last) / static_cast<double>(after + 1);
}

void check_rate(double hz, const char* flag) {
  if (!(std::isfinite(hz) && hz > 0))
    throw core::InputError(core::SourceLocation(flag), "expected a rate in Hz above 0, got " + std::to_string(hz));
}

int count_scans(const std::vector<RawStamp>& stamps) {
  return static_cast<int>(std::count_if(stamps.begin(), stamps.end(), [](const RawStamp& s) { return s.is_scan; }));
}

}  // namespace

const char* to_string(TimeDefect defect) {
  switch (defect) {
    case TimeDefect::none: return "none";
    case TimeDefect::missing: return "missing";
    case TimeDefect::zero: return "zero";
    case TimeDefect::rounded: return "rounded";
    case TimeDefect::duplicated: return "duplicated";
    case TimeDefect::backwards: return "backwards";
    case TimeDefect::outlier: return "outlier";
  }
  return "?";
}

RepairedTimes repair_times(const std::vector<RawStamp>& stamps, const TimeRepairOptions& options) {
  RepairedTimes out;
  out.seconds.assign(stamps.size(), 0.0);
  out.defects.assign(stamps.size(), TimeDefect::none);
  if (options.rate_hz) check_rate(*options.rate_hz, "--rate");
  check_rate(options.default_rate_hz, "default rate");
  if (stamps.empty()) return out;

  const double fallback_period = 1.0 / options.rate_hz.value_or(options.default_rate_hz);
  const Candidates candidates = sound_times(stamps, out.defects);
  double period = median_positive_gap(candidates.time);
  if (period <= 0) period = fallback_period;
  const std::vector<std::size_t> anchors = choose_anchors(candidates, period, out.defects);
  out.rounded_runs = count_rounded_runs(stamps, out.defects);
  for (const std::size_t a : anchors) out.usable_scans += stamps[a].is_scan ? 1 : 0;

  out.record_order = options.rate_hz || anchors.empty() || 2 * out.usable_scans < count_scans(stamps);
  if (out.record_order) {
    out.rate_hz = options.rate_hz.value_or(options.default_rate_hz);
    out.nominal_period = 1.0 / out.rate_hz;
    order_times(stamps, out);
  } else {
    std::vector<double> anchor_times;
    for (const std::size_t a : anchors) anchor_times.push_back(stamps[a].time);
    const double anchor_period = median_positive_gap(anchor_times);
    out.nominal_period = anchor_period > 0 ? anchor_period : period;
    log_times(stamps, anchors, out);
  }
  const double t0 = out.seconds.front();
  for (double& s : out.seconds) s -= t0;
  return out;
}

}  // namespace wallslam::carmen
