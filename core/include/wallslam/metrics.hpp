#pragma once
// What a run measures: per-node counters, values, fault counts and the time
// spent in each node's handlers (the pipeline stages), written to
// metrics.json at the end of a run.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wallslam::core {

class NodeMetrics {
 public:
  explicit NodeMetrics(std::string node = "") : node_(std::move(node)) {}

  void count(const std::string& name, int64_t delta = 1) { counters_[name] += delta; }
  void set(const std::string& name, double value) { values_[name] = value; }
  int64_t counter(const std::string& name) const;

  // A sensor fault or bad message that the node survived: counted under
  // faults.<kind>, and warned about on stderr the first times it happens.
  void fault(const std::string& kind, const std::string& message);
  int64_t faults(const std::string& kind) const;
  // A fault that discarded a message of input `port`. A node that drops at
  // least 80 % (and at least kDropFloor) of a port's messages for one reason
  // has lost that input: the run fails with dominant_drop() as its reason.
  // (Sensor faults that cost a fraction of the input stay faults.)
  void dropped(const std::string& kind, const std::string& port, const std::string& message);
  void received(const std::string& port) { ++received_[port]; }
  int64_t received_count(const std::string& port) const;
  static constexpr int64_t kDropFloor = 10;
  std::optional<std::string> dominant_drop() const;
  // The node's output is meaningless (say, a SLAM that never saw a wall is
  // dead reckoning): the run fails with this reason, outputs still written.
  void failed(const std::string& reason) { failure_ = reason; }
  // Why the run must fail because of this node: failed(), else a dominant drop.
  std::optional<std::string> failure() const;
  const std::map<std::string, int64_t>& fault_counts() const { return faults_; }

  // One entry of the list `list` (say, a repair the filter made), written
  // under "records" in metrics.json.
  void record(const std::string& list, nlohmann::ordered_json entry) { records_[list].push_back(std::move(entry)); }
  // What one such entry cost (ms): not reproducible, so written with the
  // timing, under "<list>_ms".
  void record_time(const std::string& list, double ms) { record_ms_[list].push_back(ms); }

  void add_stage_time(double seconds) { stage_seconds_.push_back(static_cast<float>(seconds)); }
  const std::vector<float>& stage_times() const { return stage_seconds_; }
  double total_stage_seconds() const;

  // {"counters":..., "values":..., "faults":...}; timing separately, since it
  // is the only part of a run that is not reproducible.
  nlohmann::ordered_json to_json() const;
  // Calls, total, median, p99 and max of the stage's times; over an input
  // longer than two minutes also the p99 of the first and the last minute
  // (the calls of each, taken as spread evenly over the input): whether a
  // stage slows down as the map grows.
  nlohmann::ordered_json timing_json(double input_seconds = 0) const;

 private:
  std::string node_;
  std::map<std::string, int64_t> counters_;
  std::map<std::string, double> values_;
  std::map<std::string, int64_t> faults_;
  std::map<std::string, int64_t> received_;  // per input port
  struct Drop {
    std::string port, message;  // the first message says what was dropped and why
    int64_t count = 0;
  };
  std::map<std::string, Drop> drops_;  // per fault kind
  std::optional<std::string> failure_;
  std::vector<float> stage_seconds_;
  std::map<std::string, std::vector<nlohmann::ordered_json>> records_;
  std::map<std::string, std::vector<double>> record_ms_;
};

// Charges the wall time of a scope to a node's stage timing.
class ScopedStageTimer {
 public:
  explicit ScopedStageTimer(NodeMetrics& m) : m_(m), t0_(std::chrono::steady_clock::now()) {}
  ~ScopedStageTimer() {
    m_.add_stage_time(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count());
  }

 private:
  NodeMetrics& m_;
  std::chrono::steady_clock::time_point t0_;
};

// Median and p99 (seconds) of a list of durations.
struct TimingSummary {
  std::size_t calls = 0;
  double total = 0, median = 0, p99 = 0, max = 0;
};
TimingSummary summarize_times(std::vector<float> seconds);

}  // namespace wallslam::core
