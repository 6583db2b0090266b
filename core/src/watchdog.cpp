#include "wallslam/watchdog.hpp"

#include <algorithm>
#include <cstdio>

namespace wallslam::core {

StepWatchdog::StepWatchdog(double limit_s, std::function<void(const std::string&)> report)
    : limit_s_(limit_s), report_(std::move(report)) {
  if (limit_s_ > 0) thread_ = std::thread([this] { watch(); });
}

StepWatchdog::~StepWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void StepWatchdog::begin(uint64_t step, double input_s) {
  if (limit_s_ <= 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  in_step_ = true;
  step_reported_ = false;
  step_ = step;
  input_s_ = input_s;
  started_ = std::chrono::steady_clock::now();
}

void StepWatchdog::end() {
  if (limit_s_ <= 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  in_step_ = false;
}

uint64_t StepWatchdog::reported() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reported_;
}

void StepWatchdog::watch() {
  const auto period = std::chrono::duration<double>(std::clamp(limit_s_ / 4, 0.01, 1.0));
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, period);
    if (stop_ || !in_step_ || step_reported_) continue;
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    if (took < limit_s_) continue;
    step_reported_ = true;
    ++reported_;
    char text[160];
    std::snprintf(text, sizeof text, "step %llu (at %.1f s of input) has not returned for %.0f s",
                  static_cast<unsigned long long>(step_), input_s_, took);
    const std::string message = text;
    lock.unlock();  // the report may take its time; the runner must not wait on it
    report_(message);
    lock.lock();
  }
}

}  // namespace wallslam::core
