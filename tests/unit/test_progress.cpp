// Progress lines: what they say, and how often they come on a terminal and
// off one. Samples carry their own elapsed time, so nothing here waits.
#include <gtest/gtest.h>

#include <sstream>

#include "test_support.hpp"
#include "wallslam/console.hpp"
#include "wallslam/progress.hpp"

using namespace wallslam::core;
using wallslam::test::count_of;

namespace {

ProgressSample at(double elapsed, std::optional<double> fraction, uint64_t count = 0) {
  ProgressSample s;
  s.elapsed_s = elapsed;
  s.fraction = fraction;
  s.count = count;
  return s;
}


}  // namespace

TEST(Progress, SaysPercentRateAndEtaWhenTheLengthIsKnown) {
  ProgressSample s = at(10, 0.25, 4000);
  s.input_s = 500.0;
  s.unit = "source steps";
  EXPECT_EQ(describe_progress(s), "25%, 500.0 s of input, 50x real time, 4000 source steps, 10s elapsed, ETA 30s");
}

TEST(Progress, SaysElapsedTimeOnlyWhenTheLengthIsUnknown) {
  const std::string line = describe_progress(at(75, std::nullopt, 12));
  EXPECT_EQ(line, "12 steps, 1m15s elapsed");
  EXPECT_EQ(line.find("ETA"), std::string::npos);
}

TEST(Progress, OffATerminalPrintsOnePlainLinePerMilestone) {
  std::ostringstream out;
  Console console(out, /*terminal=*/false);
  ProgressMeter meter(console, "run");
  for (int i = 0; i <= 1000; ++i) meter.update(at(i * 0.01, i / 1000.0, i));
  meter.finish(at(10, 1.0, 1000));
  const std::string text = out.str();
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(count_of(text, "\n"), 10) << text;  // 10%, 20%, ... 100%
  EXPECT_NE(text.find("run: 10%,"), std::string::npos) << text;
  EXPECT_NE(text.find("run: 100%,"), std::string::npos) << text;
}

TEST(Progress, OffATerminalWithoutALengthPrintsAtAPeriodOfWallTime) {
  std::ostringstream out;
  Console console(out, false);
  ProgressOptions o;
  o.plain_period_s = 10;
  ProgressMeter meter(console, "run", o);
  for (int i = 0; i <= 350; ++i) meter.update(at(i * 0.1, std::nullopt, i));  // 35 s
  EXPECT_EQ(count_of(out.str(), "\n"), 3) << out.str();  // at 10, 20 and 30 s
}

TEST(Progress, OnATerminalOneLineIsRedrawnAndMessagesGoAboveIt) {
  std::ostringstream out;
  Console console(out, /*terminal=*/true);
  ProgressMeter meter(console, "run");
  meter.update(at(0, 0.0));
  meter.update(at(0.5, 0.5));
  console.message("wallslam: warning: something");
  meter.update(at(0.55, 0.55));  // too soon after the last redraw: not drawn
  meter.finish(at(1, 1.0));
  const std::string text = out.str();
  // Every redraw and the message start by clearing the line in place.
  EXPECT_EQ(count_of(text, "\r\033[K"), 3) << text;
  // The message is on a line of its own, and the status is drawn again after it.
  EXPECT_NE(text.find("\r\033[Kwallslam: warning: something\nrun: 50%"), std::string::npos) << text;
  EXPECT_EQ(text.find("55%"), std::string::npos) << text;
  EXPECT_EQ(text.substr(text.size() - 1), "\n");  // the last state ends its line
  EXPECT_EQ(count_of(text, "\n"), 2) << text;
}

TEST(Progress, QuietShowsNothing) {
  std::ostringstream out;
  Console console(out, true);
  console.set_quiet(true);
  ProgressMeter meter(console, "run");
  meter.update(at(0, 0.5));
  console.message("a warning");
  meter.finish(at(1, 1.0));
  EXPECT_EQ(out.str(), "");
}

TEST(Progress, OffATerminalALengthLearnedLateStillGivesItsMilestones) {
  // An explorer's budget is known only once it has a pose: the first
  // samples have no length.
  std::ostringstream out;
  Console console(out, false);
  ProgressMeter meter(console, "run");
  for (int i = 0; i < 5; ++i) meter.update(at(i * 0.001, std::nullopt, i));
  for (int i = 0; i <= 100; ++i) meter.update(at(0.01 + i * 0.001, i / 100.0, i));
  EXPECT_EQ(count_of(out.str(), "\n"), 10) << out.str();
}
