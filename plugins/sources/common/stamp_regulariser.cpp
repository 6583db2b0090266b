#include "stamp_regulariser.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wallslam/metrics.hpp"
#include "wallslam/plugin.hpp"

namespace wallslam::sources {

namespace {
constexpr double kGapSigmas = 8;       // an interval this far above the mean is a gap, not jitter
constexpr double kGapIntervals = 4;    // ... and at least this many mean intervals long
constexpr double kOffClockSigmas = 5;  // a stamp this far off the clock is not believed
constexpr int kOffClockRestart = 3;    // this many in a row: the clock stepped; restart it
constexpr std::size_t kSpan = 32;      // intervals in the long span that tells the rate's wander from jitter
}  // namespace

double StreamClock::measurement_variance() const { return std::max(0.0, -lag1_); }

double StreamClock::process_variance() const {
  // Jitter does not add up over a span, the rate's wander does. Floor: it
  // may wander by a thousandth of the interval per reading.
  const double floor = std::pow(1e-3 * mean_, 2) + 1e-12;
  if (spans_ < options_.warmup) return std::max(var_ - 2 * measurement_variance(), floor);
  return std::max((span_var_ - var_) / double(kSpan - 1), floor);
}

double StreamClock::jitter_s() const { return std::sqrt(measurement_variance()); }

bool StreamClock::is_gap(double interval) const {
  if (intervals_ < options_.warmup) return false;
  return interval > mean_ + kGapSigmas * std::sqrt(var_) && interval > kGapIntervals * mean_;
}

void StreamClock::update_moments(double z, double interval) {
  span_.push_back(z);
  if (span_.size() > kSpan + 1) span_.pop_front();
  if (span_.size() == kSpan + 1) {
    ++spans_;
    const double span = span_.back() - span_.front();
    const double w = std::max(1.0 / double(spans_), 1.0 / options_.window);
    span_mean_ += w * (span - span_mean_);
    span_var_ += w * ((span - span_mean_) * (span - span_mean_) - span_var_);
  }
  ++intervals_;
  const double w = std::max(1.0 / double(intervals_), 1.0 / options_.window);
  mean_ += w * (interval - mean_);
  const double deviation = interval - mean_;
  var_ += w * (deviation * deviation - var_);
  if (intervals_ > 1) lag1_ += w * (deviation * previous_deviation_ - lag1_);
  previous_deviation_ = deviation;
  disorder_ += w * ((interval < 0 ? 1.0 : 0.0) - disorder_);
}

void StreamClock::start_clock() {
  // Least squares z_i = a + rate * i over the last `warmup` stamps
  // (i = 0..n-1), read at the newest.
  const std::size_t count = std::min(span_.size(), std::size_t(options_.warmup));
  const auto first = span_.end() - static_cast<std::ptrdiff_t>(count);
  const double n = double(count);
  double si = 0, sz = 0, sii = 0, siz = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double z = first[static_cast<std::ptrdiff_t>(i)];
    si += double(i);
    sz += z;
    sii += double(i) * double(i);
    siz += double(i) * z;
  }
  const double denominator = n * sii - si * si;
  rate_ = (n * siz - si * sz) / denominator;
  clock_ = (sz - rate_ * si) / n + rate_ * (n - 1);
  // The line's covariance at its newest point, for noise r per stamp.
  const double r = measurement_variance();
  c_rr_ = r * n / denominator;
  c_tr_ = c_rr_ * (n - 1 - si / n);
  c_tt_ = r / n + c_rr_ * std::pow(n - 1 - si / n, 2);
}

void StreamClock::advance_clock(double z) {
  clock_ += rate_;
  c_tt_ += 2 * c_tr_ + c_rr_ + process_variance();
  c_tr_ += c_rr_;
  c_rr_ += std::pow(1e-4 * rate_, 2);  // the rate itself may wander, slowly
  const double s = c_tt_ + std::max(measurement_variance(), 1e-12);
  const double innovation = z - clock_;
  const bool off_clock = std::abs(innovation) > kOffClockSigmas * std::sqrt(s) + 1e-6;
  if (off_clock && ++off_clock_run_ < kOffClockRestart) {
    skip_interval_ = true;  // the clock's prediction stands
    return;
  }
  if (off_clock) {  // the clock stepped: restart it at this stamp
    clock_ = z;
    c_tt_ = measurement_variance();
  } else {
    const double k_t = c_tt_ / s, k_r = c_tr_ / s;
    clock_ += k_t * innovation;
    rate_ += k_r * innovation;
    c_rr_ -= k_r * c_tr_;
    c_tt_ *= 1 - k_t;
    c_tr_ *= 1 - k_t;
  }
  off_clock_run_ = 0;
}

int64_t StreamClock::regularise(int64_t stamp) {
  went_backwards_ = n_ > 0 && stamp < newest_raw_;
  newest_raw_ = n_ == 0 ? stamp : std::max(newest_raw_, stamp);
  if (n_++ == 0) origin_ = last_out_ = stamp;
  const double z = double(stamp - origin_) * 1e-6;
  const double interval = z - previous_;
  previous_ = z;

  const bool gap = n_ > 1 && is_gap(interval);
  if (gap) {
    // An outage: the clock restarts at the first reading after it.
    ++gaps_;
    span_.clear();
    clock_ = z;
    c_tt_ = measurement_variance();
    skip_interval_ = false;
  } else if (engaged_) {
    const bool was_skipped = skip_interval_;
    skip_interval_ = false;
    advance_clock(z);
    if (!was_skipped && !skip_interval_) update_moments(z, interval);
  } else if (n_ > 1) {
    update_moments(z, interval);
  }
  if (!engaged_ && options_.enabled && intervals_ >= options_.warmup && span_.size() >= std::size_t(options_.warmup) &&
      disorder_ >= options_.min_disorder && jitter_s() > options_.engage_ratio * mean_) {
    engaged_ = true;
    start_clock();
  }
  if (!engaged_) return stamp;
  const int64_t out = std::max(origin_ + static_cast<int64_t>(std::llround(clock_ * 1e6)), last_out_ + 1);
  if (out != stamp) ++restamped_;
  last_out_ = out;
  return out;
}

void StampRegulariser::declare(core::PluginSpec& spec) {
  spec.choice("restamp", "auto", {"auto", "off"},
              "Sensor stamps that jitter out of order (by a good share of their interval) are re-derived from "
              "each stream's rate (auto), or always kept as they came (off)");
}

StampRegulariserOptions StampRegulariser::options_from(const core::Params& params) {
  StampRegulariserOptions o;
  o.enabled = params.get_string("restamp") == "auto";
  return o;
}

int64_t StampRegulariser::regularise(const std::string& stream, int64_t stamp, core::NodeMetrics& metrics) {
  StreamClock& clock = clocks_.try_emplace(stream, options_).first->second;
  const bool was_engaged = clock.engaged();
  const int64_t out = clock.regularise(stamp);
  if (clock.went_backwards())
    metrics.fault("time_backwards", "timestamps of '" + stream + "' go backwards at " + std::to_string(stamp) + " us");
  if (clock.engaged() && !was_engaged) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "timestamps of '%s' jitter by %.0f ms (1 sigma) against a %.0f ms interval; re-stamped from its "
                  "rate from here on",
                  stream.c_str(), clock.jitter_s() * 1e3, clock.interval_s() * 1e3);
    metrics.fault("stamp_jitter", line);
  }
  return out;
}

void StampRegulariser::report(core::NodeMetrics& metrics) const {
  for (const auto& [stream, clock] : clocks_) {
    if (!clock.engaged()) continue;
    metrics.count("restamped", clock.restamped());
    metrics.set("restamp." + stream + ".jitter_ms", clock.jitter_s() * 1e3);
    metrics.set("restamp." + stream + ".interval_ms", clock.interval_s() * 1e3);
    metrics.count("restamp." + stream + ".gaps", clock.gaps());
  }
}

}  // namespace wallslam::sources
