#include "wallslam/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "wallslam/console.hpp"

namespace wallslam::core {

int64_t NodeMetrics::counter(const std::string& name) const {
  auto it = counters_.find(name);
  return it == counters_.end() ? 0 : it->second;
}

int64_t NodeMetrics::faults(const std::string& kind) const {
  auto it = faults_.find(kind);
  return it == faults_.end() ? 0 : it->second;
}

void NodeMetrics::fault(const std::string& kind, const std::string& message) {
  const int64_t n = ++faults_[kind];
  // First three, then every power of ten: visible without flooding.
  const bool power_of_ten = n >= 10 && std::pow(10.0, std::floor(std::log10(double(n)))) == double(n);
  if (n <= 3 || power_of_ten)
    Console::standard_error().message("wallslam: warning: [" + node_ + "] " + message +
                                      (n > 1 ? " (" + kind + " x" + std::to_string(n) + ")" : ""));
}

void NodeMetrics::dropped(const std::string& kind, const std::string& port, const std::string& message) {
  Drop& d = drops_[kind];
  if (d.count++ == 0) {
    d.port = port;
    d.message = message;
  }
  fault(kind, message);
}

int64_t NodeMetrics::received_count(const std::string& port) const {
  auto it = received_.find(port);
  return it == received_.end() ? 0 : it->second;
}

std::optional<std::string> NodeMetrics::dominant_drop() const {
  for (const auto& [kind, d] : drops_) {
    const int64_t in = std::max(received_count(d.port), d.count);
    if (d.count >= kDropFloor && 5 * d.count >= 4 * in)
      return "node '" + node_ + "' dropped " + std::to_string(d.count) + " of " + std::to_string(in) + " '" + d.port +
             "' messages: " + d.message + " (" + kind + ")";
  }
  return std::nullopt;
}

std::optional<std::string> NodeMetrics::failure() const {
  if (failure_) return "node '" + node_ + "': " + *failure_;
  return dominant_drop();
}

double NodeMetrics::total_stage_seconds() const {
  return std::accumulate(stage_seconds_.begin(), stage_seconds_.end(), 0.0);
}

nlohmann::ordered_json NodeMetrics::to_json() const {
  nlohmann::ordered_json j;
  j["counters"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : counters_) j["counters"][k] = v;
  j["values"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : values_) j["values"][k] = v;
  j["faults"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : faults_) j["faults"][k] = v;
  j["received"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : received_) j["received"][k] = v;
  for (const auto& [list, entries] : records_) j["records"][list] = entries;
  return j;
}

nlohmann::ordered_json NodeMetrics::timing_json(double input_seconds) const {
  const TimingSummary t = summarize_times(stage_seconds_);
  nlohmann::ordered_json j;
  j["calls"] = t.calls;
  j["total_s"] = t.total;
  j["median_us"] = t.median * 1e6;
  j["p99_us"] = t.p99 * 1e6;
  j["max_us"] = t.max * 1e6;
  if (input_seconds > 120 && stage_seconds_.size() >= 100) {
    const auto n = std::max<std::ptrdiff_t>(
        1, static_cast<std::ptrdiff_t>(static_cast<double>(stage_seconds_.size()) * 60 / input_seconds));
    const auto& v = stage_seconds_;
    j["p99_first_minute_us"] = summarize_times({v.begin(), v.begin() + n}).p99 * 1e6;
    j["p99_last_minute_us"] = summarize_times({v.end() - n, v.end()}).p99 * 1e6;
  }
  for (const auto& [list, ms] : record_ms_) j[list + "_ms"] = ms;
  return j;
}

TimingSummary summarize_times(std::vector<float> seconds) {
  TimingSummary t;
  t.calls = seconds.size();
  if (seconds.empty()) return t;
  t.total = std::accumulate(seconds.begin(), seconds.end(), 0.0);
  std::sort(seconds.begin(), seconds.end());
  t.median = seconds[seconds.size() / 2];
  t.p99 = seconds[std::min(seconds.size() - 1, static_cast<std::size_t>(0.99 * seconds.size()))];
  t.max = seconds.back();
  return t;
}

}  // namespace wallslam::core
