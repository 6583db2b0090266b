// A node's own thread: its jobs run one at a time in the order posted,
// drain() waits for all of them, and a job's failure comes back on the
// posting side once, the node's later jobs dropped.

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "wallslam/node_worker.hpp"

using wallslam::core::NodeWorker;

TEST(NodeWorker, RunsTheJobsInTheirOrderAndDrainWaitsForAll) {
  std::vector<int> done;  // written by the worker only, read after drain()
  NodeWorker worker(4);   // fewer than the jobs: posting waits for the thread
  for (int i = 0; i < 100; ++i) worker.post([&done, i] { done.push_back(i); });
  worker.drain();
  ASSERT_EQ(done.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(done[static_cast<std::size_t>(i)], i);
}

TEST(NodeWorker, AFailedJobIsThrownOnceAndTheJobsAfterItAreDropped) {
  std::vector<int> done;
  NodeWorker worker;
  // Thrown by whichever call comes after the failure: the third post, if
  // the thread got there first, or drain().
  int thrown = 0;
  try {
    worker.post([&done] { done.push_back(1); });
    worker.post([] { throw std::runtime_error("bad message 7"); });
    worker.post([&done] { done.push_back(3); });
    worker.drain();
  } catch (const std::runtime_error& e) {
    ++thrown;
    EXPECT_STREQ(e.what(), "bad message 7");
  }
  EXPECT_EQ(thrown, 1);
  worker.post([&done] { done.push_back(4); });  // dropped, and no second throw
  EXPECT_NO_THROW(worker.drain());
  EXPECT_EQ(done, std::vector<int>{1});
}
