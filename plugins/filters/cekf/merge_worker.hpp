#pragma once
// A thread that does a merge's slices off the scan path. The filter joins
// it at the step where the merge, done slice by slice on the scan path,
// would have finished, so the answer and the moment it is used do not
// depend on the thread's speed. Copying or ending the filter joins it
// first: a copy never has a thread and holds the finished work.

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <utility>

namespace wallslam::filters {

// A count that threads take numbers from; a copy starts from the
// original's count.
class SliceCounter {
 public:
  SliceCounter() = default;
  SliceCounter(const SliceCounter& other) : n_(other.value()) {}
  SliceCounter& operator=(const SliceCounter& other) {
    n_.store(other.value());
    return *this;
  }
  std::size_t next() { return n_.fetch_add(1); }
  std::size_t value() const { return n_.load(); }

 private:
  std::atomic<std::size_t> n_{0};
};

class MergeWorker {
 public:
  MergeWorker() = default;
  MergeWorker(const MergeWorker& other) { other.join(); }
  MergeWorker& operator=(const MergeWorker& other) {
    join();
    other.join();
    return *this;
  }
  ~MergeWorker() { join(); }

  void start(std::function<void()> work) {
    join();
    error_ = nullptr;
    thread_ = std::thread([this, work = std::move(work)] {
      try {
        work();
      } catch (...) {
        error_ = std::current_exception();
      }
    });
  }
  // Waits for the work; what it threw is thrown here.
  void finish() {
    join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }
  void join() const {
    if (thread_.joinable()) thread_.join();
  }

 private:
  mutable std::thread thread_;
  std::exception_ptr error_;
};

}  // namespace wallslam::filters
