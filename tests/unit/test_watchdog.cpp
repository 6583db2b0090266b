// The step watchdog: a step that does not return is reported (once, with
// its number and input time); steps that return are not. The test waits for
// the report as an event, not for a time.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>

#include "wallslam/watchdog.hpp"

using wallslam::core::StepWatchdog;

namespace {

struct Reports {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::string> lines;
  void add(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex);
    lines.push_back(line);
    changed.notify_all();
  }
  // Waits until there are `n` reports (at most a minute: a failure, not a timing).
  bool wait_for(std::size_t n) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, std::chrono::seconds(60), [&] { return lines.size() >= n; });
  }
};

}  // namespace

TEST(StepWatchdog, AStepThatDoesNotReturnIsReportedWithItsNumberAndInputTime) {
  Reports reports;
  StepWatchdog watchdog(0.02, [&](const std::string& m) { reports.add(m); });
  watchdog.begin(7, 12.5);
  ASSERT_TRUE(reports.wait_for(1));
  EXPECT_EQ(reports.lines[0].rfind("step 7 (at 12.5 s of input) has not returned for ", 0), 0u) << reports.lines[0];
  watchdog.end();
  watchdog.begin(8, 13.0);  // the next slow step is reported on its own
  ASSERT_TRUE(reports.wait_for(2));
  EXPECT_EQ(reports.lines[1].rfind("step 8 ", 0), 0u) << reports.lines[1];
  watchdog.end();
  EXPECT_EQ(watchdog.reported(), 2u);
}

TEST(StepWatchdog, StepsThatReturnAreNotReported) {
  Reports reports;
  StepWatchdog watchdog(3600, [&](const std::string& m) { reports.add(m); });
  for (uint64_t i = 0; i < 1000; ++i) {
    watchdog.begin(i, i * 0.1);
    watchdog.end();
  }
  EXPECT_EQ(watchdog.reported(), 0u);
  EXPECT_TRUE(reports.lines.empty());
}

TEST(StepWatchdog, OffWithNoLimit) {
  StepWatchdog watchdog(0, [](const std::string&) { FAIL() << "reported while off"; });
  watchdog.begin(1, 0);
  watchdog.end();
  EXPECT_EQ(watchdog.reported(), 0u);
}
