#pragma once
// Timestamps re-derived from a stream's rate when its own stamps jitter.
//
// A sensor's readings arrive in the order they were taken, but a driver
// that stamps them on a busy host can stamp them out of order: jitter of
// the order of the reading interval. Each stream is modelled as a clock
// that advances by its mean interval plus a small random walk (the rate's
// own irregularity, variance q per reading), read with noise (the
// stamping jitter, variance r). Both are identified from the stamps
// themselves: the intervals' lag-1 autocovariance is -r, the variance of
// one interval q + 2r and that of L intervals together L q + 2r. A Kalman filter of the clock and its rate, started from a
// least-squares line through the recent stamps, gives each reading its
// stamp.
//
// Where the stamps are in order, or their jitter is small against the
// interval (below `engage_ratio` of it), the stream's stamps go out as
// they came (and out-of-order ones are left to the consumers, which drop
// them). Only once a stream has shown both, disorder and a jitter the rate
// model explains, are its stamps replaced, from then on, always increasing.
// Gaps (an outage) restart the clock at the first stamp after them; a stamp
// far off the clock (a backward step) is replaced by the clock's.

#include <cstdint>
#include <deque>
#include <map>
#include <string>

namespace wallslam::core {
class NodeMetrics;
struct PluginSpec;
class Params;
}  // namespace wallslam::core

namespace wallslam::sources {

struct StampRegulariserOptions {
  bool enabled = true;        // `restamp: auto`; off: stamps as they came
  double engage_ratio = 0.25; // jitter (1 sigma) against the mean interval that engages it
  double min_disorder = 0.005;  // share of recent intervals that went backwards, too
  int warmup = 30;            // readings before the noise is judged (and the clock's first line)
  double window = 1000;       // readings the moments average over
};

// One stream's clock.
class StreamClock {
 public:
  explicit StreamClock(const StampRegulariserOptions& options) : options_(options) {}

  // The stamp this reading goes out with.
  int64_t regularise(int64_t stamp);

  bool engaged() const { return engaged_; }
  bool went_backwards() const { return went_backwards_; }  // the last raw stamp was older than one before it
  double jitter_s() const;          // estimated stamping noise, 1 sigma
  double interval_s() const { return engaged_ ? rate_ : mean_; }
  int64_t restamped() const { return restamped_; }
  int64_t gaps() const { return gaps_; }

 private:
  void update_moments(double z, double interval);
  double measurement_variance() const;
  double process_variance() const;
  bool is_gap(double interval) const;
  void start_clock();               // from the line through the last `warmup` stamps
  void advance_clock(double z);     // one reading: predict, and update unless it is off the clock

  StampRegulariserOptions options_;
  int64_t origin_ = 0;        // the first stamp: the clock runs in seconds after it
  int64_t n_ = 0;             // readings seen
  int64_t newest_raw_ = 0;    // the newest raw stamp so far
  int64_t last_out_ = 0;
  double previous_ = 0;       // the previous raw stamp (s after origin)
  bool skip_interval_ = false;  // the previous reading was off the clock: its interval says nothing
  std::deque<double> span_;     // the last kSpan + 1 stamps on the clock since a gap: the long intervals, and
                                // the first line of the clock
  // The intervals' moments (exponentially weighted): one interval's mean,
  // variance and lag-1 covariance, and the variance of kSpan together.
  double mean_ = 0, var_ = 0, lag1_ = 0, previous_deviation_ = 0, disorder_ = 0;
  double span_mean_ = 0, span_var_ = 0;
  int64_t spans_ = 0;
  int64_t intervals_ = 0;
  // The clock (s), its rate (s per reading) and their covariance.
  double clock_ = 0, rate_ = 0, c_tt_ = 0, c_tr_ = 0, c_rr_ = 0;
  int off_clock_run_ = 0;
  bool engaged_ = false, went_backwards_ = false;
  int64_t restamped_ = 0, gaps_ = 0;
};

// The clocks of all of a source's streams, by name (port and sensor label).
class StampRegulariser {
 public:
  explicit StampRegulariser(StampRegulariserOptions options = {}) : options_(options) {}

  // The `restamp` parameter of a source, and the options it chooses.
  static void declare(core::PluginSpec& spec);
  static StampRegulariserOptions options_from(const core::Params& params);

  // The stamp a reading of `stream` goes out with. Time going backwards
  // within the stream is counted as a fault in `metrics`, and a stream
  // whose clock engages is reported once.
  int64_t regularise(const std::string& stream, int64_t stamp, core::NodeMetrics& metrics);

  // Per re-stamped stream: its jitter, interval and how many stamps moved.
  void report(core::NodeMetrics& metrics) const;

 private:
  StampRegulariserOptions options_;
  std::map<std::string, StreamClock> clocks_;
};

}  // namespace wallslam::sources
