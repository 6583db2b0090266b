#pragma once
// Says when a step of a run has not returned for a while: a node stuck in a
// loop, a global update far dearer than expected, a peer's answer that never
// comes. A thread of its own watches the runner's steps; the report is a
// warning, the run goes on.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace wallslam::core {

class StepWatchdog {
 public:
  // limit_s <= 0: no thread, nothing watched. `report` is called from the
  // watchdog's thread, once per step that passes the limit.
  StepWatchdog(double limit_s, std::function<void(const std::string&)> report);
  ~StepWatchdog();
  StepWatchdog(const StepWatchdog&) = delete;
  StepWatchdog& operator=(const StepWatchdog&) = delete;

  void begin(uint64_t step, double input_s);
  void end();
  uint64_t reported() const;  // steps that passed the limit so far

 private:
  void watch();

  double limit_s_;
  std::function<void(const std::string&)> report_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false, in_step_ = false, step_reported_ = false;
  uint64_t step_ = 0, reported_ = 0;
  double input_s_ = 0;
  std::chrono::steady_clock::time_point started_;
  std::thread thread_;
};

}  // namespace wallslam::core
