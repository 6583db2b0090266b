#pragma once
// A thread of a node's own (`thread: true` in the pipeline): the bus hands
// it the node's messages in the order they came and goes on, and the node's
// handlers run on the thread, one at a time and in that order. For nodes
// that publish nothing (sinks such as the OctoMap builder): what they
// compute reaches no other node, so their outputs are those of a run
// without the thread, byte for byte, and only their work overlaps the
// rest of the pipeline's. The runner hands such a node its finish() too,
// once every node that sends it messages has finished (runner.cpp).
//
// The queue is bounded: when the node falls behind by `capacity` messages
// the bus waits for it, so memory stays bounded too. A handler's exception
// is kept, the node's later messages are dropped, and the exception is
// thrown again on the bus's thread at the next message or at drain(): the
// run fails there as it would have at the message itself.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace wallslam::core {

class NodeWorker {
 public:
  explicit NodeWorker(std::size_t capacity = 64);
  ~NodeWorker();
  NodeWorker(const NodeWorker&) = delete;
  NodeWorker& operator=(const NodeWorker&) = delete;

  // Queues a job; waits while `capacity` are queued. Throws a failed
  // job's exception instead, once; drops the job once that is done.
  void post(std::function<void()> job);
  // Waits until every job posted has run; throws a failed job's exception.
  void drain();

 private:
  void run();
  void rethrow_failure();  // with mutex_ held

  const std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr failure_;  // a job's, not yet thrown again
  bool failed_ = false;         // thrown: later jobs are dropped
  std::thread thread_;  // last: starts once the rest is set up
};

}  // namespace wallslam::core
