// Outputs when the disk will not take them, or the target is not a file, and
// runs cut short on purpose.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace wallslam::test;
namespace fs = std::filesystem;

namespace {

std::string pipeline(const std::string& name) { return (share_dir() / "pipelines" / name).string(); }

std::string last_line(const std::string& text) {
  std::string s = text;
  while (!s.empty() && s.back() == '\n') s.pop_back();
  const auto nl = s.rfind('\n');
  return nl == std::string::npos ? s : s.substr(nl + 1);
}

}  // namespace

// A file size limit makes writes fail part way, as a full disk does.
TEST(OutputFaults, AFullDiskFailsTheRunWithoutLeavingATruncatedFile) {
  TempDir dir("full_disk");
  const auto r = run_shell("trap '' XFSZ; ulimit -f 100; exec '" + cli().string() + "' run '" +
                           pipeline("dead_reckoning.yaml") + "' --max-seconds 60 --out '" + dir.path().string() +
                           "' -q");
  EXPECT_EQ(r.exit_code, 1);
  const std::string line = last_line(r.err);
  EXPECT_EQ(line.rfind("wallslam: error: cannot write " + dir.path().string() + "/", 0), 0u) << r.err;
  EXPECT_NE(line.find("File too large"), std::string::npos) << r.err;
  // What was written is whole: every trajectory ends with a full line, and
  // metrics.json parses and carries the error.
  for (const auto& f : list_files(dir.path())) {
    EXPECT_NE(f[0], '.') << "temporary left: " << f;
    if (fs::path(f).extension() == ".tum") {
      EXPECT_EQ(read_file(dir / f).back(), '\n') << f;
    }
  }
  const auto metrics = nlohmann::json::parse(read_file(dir / "metrics.json"));
  EXPECT_NE(metrics.value("error", "").find("cannot write"), std::string::npos);
}

TEST(OutputFaults, SimulateRefusesAnOutputThatIsNotARegularFile) {
  TempDir dir("not_a_file");
  ASSERT_EQ(mkfifo((dir / "out.rawlog").c_str(), 0600), 0);
  const auto r = run_cli({"simulate", (share_dir() / "worlds" / "test_yard.yaml").string(), "--route",
                          (share_dir() / "worlds" / "test_yard_route.yaml").string(), "-o",
                          (dir / "out.rawlog").string(), "--duration", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("out.rawlog: it exists and is not a regular file"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_fifo(dir / "out.rawlog"));
  EXPECT_EQ(list_files(dir.path()), std::vector<std::string>{});  // nothing written beside it
}

TEST(OutputFaults, MaxSecondsStopsTheRunAndSaysSo) {
  TempDir dir("max_seconds");
  const auto r = run_cli({"run", pipeline("dead_reckoning.yaml"), "--max-seconds", "5", "--out", dir.path().string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("stopped at --max-seconds"), std::string::npos) << r.err;
  const auto metrics = nlohmann::json::parse(read_file(dir / "metrics.json"));
  EXPECT_TRUE(metrics.value("stopped_at_max_seconds", false));
  EXPECT_LE(metrics.value("sim_duration_s", 99.0), 5.0);
  EXPECT_GT(metrics.value("sim_duration_s", 0.0), 4.5);
}
