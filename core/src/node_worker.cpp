#include "wallslam/node_worker.hpp"

#include <algorithm>

namespace wallslam::core {

NodeWorker::NodeWorker(std::size_t capacity) : capacity_(std::max<std::size_t>(1, capacity)), thread_([this] { run(); }) {}

NodeWorker::~NodeWorker() {
  {
    // Normally drained by then; after a failure or an interrupt what is
    // left is not done.
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    jobs_.clear();
  }
  changed_.notify_all();
  thread_.join();
}

void NodeWorker::post(std::function<void()> job) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.size() < capacity_ || failure_; });
  rethrow_failure();
  if (failed_) return;
  jobs_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void NodeWorker::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (jobs_.empty() && !busy_) || failure_; });
  rethrow_failure();
}

void NodeWorker::rethrow_failure() {
  if (!failure_) return;
  // Once: the run's failure is reported where it surfaces, and the node
  // takes no more messages.
  std::exception_ptr f = failure_;
  failure_ = nullptr;
  jobs_.clear();
  failed_ = true;
  std::rethrow_exception(f);
}

void NodeWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !jobs_.empty() || stopping_; });
    if (jobs_.empty()) return;  // stopping, nothing left
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr error;
    try {
      job();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (error && !failed_) failure_ = error;
    if (failed_ || failure_) jobs_.clear();
    changed_.notify_all();
  }
}

}  // namespace wallslam::core
