// What `wallslam run` shows on stderr while it works: plain lines off a
// terminal, one line redrawn in place on one (under `script`, which gives the
// command a pseudo-terminal), warnings on lines of their own, nothing with -q.

#include <gtest/gtest.h>

#include <regex>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

// A 60 s drive through the test yard; `faults` are extra simulator settings.
std::string yard_rawlog(const TempDir& dir, const std::string& name, const std::vector<std::string>& faults = {}) {
  std::vector<std::string> args = {"simulate", (share_dir() / "worlds/test_yard.yaml").string(), "--route",
                                   (share_dir() / "worlds/test_yard_route.yaml").string(), "-o",
                                   (dir / (name + ".rawlog")).string(), "--duration", "60", "-q"};
  for (const auto& f : faults) args.insert(args.end(), {"--set", f});
  EXPECT_EQ(run_cli(args).exit_code, 0);
  return (dir / (name + ".rawlog")).string();
}

std::vector<std::string> run_args(const TempDir& dir, const std::string& rawlog) {
  return {"run", (share_dir() / "pipelines/slam_rawlog.yaml").string(), "--var", "RAWLOG=" + rawlog, "-o",
          (dir / "out").string()};
}


std::string quoted(const std::vector<std::string>& args) {
  std::string cmd = "'" + cli().string() + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  return cmd;
}

}  // namespace

TEST(ProgressOutput, OffATerminalAPlainLineForEveryTenthOfTheRawlog) {
  TempDir dir("progress_plain");
  const auto r = run_cli(run_args(dir, yard_rawlog(dir, "yard")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\033'), std::string::npos) << r.err;
  // Ten lines from 10% up to 100%, each whole: percentage, input time,
  // rate, steps, elapsed, and (before the end) an ETA.
  const std::regex line(R"(wallslam: (\d+)%, [0-9.]+ s of input, \d+x real time, \d+ source steps, \d+s elapsed(, ETA \d+s)?\n)");
  int lines = 0, last_percent = 0;
  for (std::sregex_iterator it(r.err.begin(), r.err.end(), line), end; it != end; ++it, ++lines) {
    const int percent = std::stoi((*it)[1]);
    EXPECT_GT(percent, last_percent);
    EXPECT_EQ((*it)[2].matched, percent < 100) << it->str();
    last_percent = percent;
  }
  EXPECT_GE(lines, 9) << r.err;  // a tenth can be skipped when the file's read-ahead jumps it
  EXPECT_LE(lines, 10) << r.err;
  EXPECT_EQ(last_percent, 100) << r.err;
  EXPECT_NE(r.err.find("\nwallslam: faults: "), std::string::npos) << r.err;
}

TEST(ProgressOutput, OnATerminalOneLineIsRedrawnWithTheWarningsAboveIt) {
  if (run_shell("command -v script").exit_code != 0) GTEST_SKIP() << "no `script` to give a terminal";
  TempDir dir("progress_terminal");
  const std::string rawlog = yard_rawlog(dir, "yard", {"stamp_backwards=0.01"});
  const auto r = run_shell("script -qec \"" + quoted(run_args(dir, rawlog)) + "\" /dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string& t = r.out;  // the terminal's output (script turns \n into \r\n)
  // Redrawn in place: each redraw clears the line first; the last state is 100%.
  EXPECT_GE(count_of(t, "\r\033[Kwallslam: "), 2) << t;
  EXPECT_NE(t.find("\r\033[Kwallslam: 100%, "), std::string::npos) << t;
  // A warning clears the status line, takes a line of its own, and the
  // status is drawn again after it.
  const std::regex warning_above(R"(\r\x1b\[Kwallslam: warning: [^\r\n]*\r\nwallslam: \d+%)");
  EXPECT_TRUE(std::regex_search(t, warning_above)) << t;
  // The summary starts on a line of its own.
  EXPECT_NE(t.find("\r\nwallslam: faults: "), std::string::npos) << t;
  EXPECT_EQ(count_of(t, "\r\n"), count_of(t, "\n")) << "no bare newline";
}

TEST(ProgressOutput, QuietShowsNeitherProgressNorWarnings) {
  TempDir dir("progress_quiet");
  auto args = run_args(dir, yard_rawlog(dir, "yard", {"stamp_backwards=0.01"}));
  args.push_back("-q");
  const auto r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(ProgressOutput, ASimulatedRawlogPlaysWithoutTimeFaults) {
  // Scans are written after the IMU readings of their sweep; across sensors
  // that is file order, not time going backwards.
  TempDir dir("progress_clean");
  const auto r = run_cli(run_args(dir, yard_rawlog(dir, "yard")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("time_backwards"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("out_of_order"), std::string::npos) << r.err;
}
