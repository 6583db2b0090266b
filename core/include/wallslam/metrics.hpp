#pragma once
// What a run measures: per-node counters, values, fault counts and the time
// spent in each node's handlers (the pipeline stages), written to
// metrics.json at the end of a run.

#include <chrono>
#include <cstdint>
#include <map>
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
  const std::map<std::string, int64_t>& fault_counts() const { return faults_; }

  void add_stage_time(double seconds) { stage_seconds_.push_back(static_cast<float>(seconds)); }
  const std::vector<float>& stage_times() const { return stage_seconds_; }
  double total_stage_seconds() const;

  // {"counters":..., "values":..., "faults":...}; timing separately, since it
  // is the only part of a run that is not reproducible.
  nlohmann::ordered_json to_json() const;
  nlohmann::ordered_json timing_json() const;

  static void set_quiet(bool quiet);

 private:
  std::string node_;
  std::map<std::string, int64_t> counters_;
  std::map<std::string, double> values_;
  std::map<std::string, int64_t> faults_;
  std::vector<float> stage_seconds_;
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
