// The CLI end to end: a small real pipeline (the SENA rawlog from MRPT's
// datasets into a trajectory file) run in one process twice and split over
// two processes, and the command-line errors users see.

#include <gtest/gtest.h>

#include <algorithm>

#include <unistd.h>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

const char* kPipeline = R"(transport: memq://
output_dir: ${OUT|out}
nodes:
  - name: source
    plugin: rawlog_player
    params: { file: ${RAWLOG} }
    publishes: { scan: SCAN, odometry: ODOM }
  - name: writer
    plugin: trajectory_writer
    subscribes: { odometry: ODOM }
)";

class Foundation : public ::testing::Test {
 protected:
  void SetUp() override {
    if (sena_rawlog().empty()) GTEST_SKIP() << "mrpt-common datasets not installed";
    write_file(dir / "p.yaml", kPipeline);
  }
  std::vector<std::string> run_args(const std::string& out) {
    return {"run", (dir / "p.yaml").string(), "--var", "RAWLOG=" + sena_rawlog().string(), "--out", out,
            "--no-timing", "-q"};
  }
  TempDir dir{"foundation"};
};

}  // namespace

TEST_F(Foundation, TwoMemqRunsGiveIdenticalBytes) {
  for (const char* out : {"a", "b"}) {
    const auto r = run_cli(run_args((dir / out).string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto files = list_files(dir / "a");
  EXPECT_EQ(files, (std::vector<std::string>{"metrics.json", "odometry.tum", "pipeline.yaml"}));
  EXPECT_EQ(files, list_files(dir / "b"));
  for (const auto& f : files) EXPECT_EQ(read_file(dir / "a" / f), read_file(dir / "b" / f)) << f;
  const std::string tum = read_file(dir / "a/odometry.tum");
  EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 224);
}

TEST_F(Foundation, SplitOverTwoProcessesOnUdpmGivesTheSameOutput) {
  ASSERT_EQ(run_cli(run_args((dir / "memq").string())).exit_code, 0);
  const std::string url = "udpm://239.255.76.67:" + std::to_string(7700 + getpid() % 200) + "?ttl=0";
  const std::string split = (dir / "split").string();
  auto args = run_args(split);
  std::string cmd = "'" + cli().string() + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  // The writer process waits for the source process, which waits for it.
  const auto r = run_shell(cmd + " --only writer --transport '" + url + "' --peer-timeout 20 & " + cmd +
                           " --only source --transport '" + url + "' --peer-timeout 20; a=$?; wait $!; b=$?; "
                           "echo $a $b");
  ASSERT_EQ(r.out, "0 0\n") << r.err;
  EXPECT_EQ(read_file(dir / "memq/odometry.tum"), read_file(dir / "split/odometry.tum"));
  EXPECT_TRUE(std::filesystem::exists(dir / "split/metrics.writer.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "split/metrics.source.json"));
}

TEST_F(Foundation, RecordedRunReplaysThroughTheLogPlayer) {
  ASSERT_EQ(run_cli([&] {
              auto a = run_args((dir / "rec").string());
              a.push_back("--record");
              a.push_back((dir / "run.lcmlog").string());
              return a;
            }()).exit_code,
            0);
  write_file(dir / "replay.yaml", R"(nodes:
  - { name: source, plugin: lcm_log_player, params: { file: run.lcmlog }, publishes: { odometry: ODOM } }
  - { name: writer, plugin: trajectory_writer, subscribes: { odometry: ODOM } }
)");
  const auto r = run_cli({"run", (dir / "replay.yaml").string(), "--out", (dir / "replay").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "rec/odometry.tum"), read_file(dir / "replay/odometry.tum"));
}

TEST_F(Foundation, MisspelledParameterFailsBeforeRunning) {
  std::string text = kPipeline;
  text.replace(text.find("file: ${RAWLOG}"), 15, "flie: ${RAWLOG}");
  write_file(dir / "typo.yaml", text);
  const auto r = run_cli({"run", (dir / "typo.yaml").string(), "--var", "RAWLOG=x", "--out", (dir / "t").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "wallslam: error: " + (dir / "typo.yaml").string() +
                       ":6:15: nodes[0] (source).params.flie: unknown parameter of plugin 'rawlog_player' "
                       "(did you mean 'file'?)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "t"));
}

TEST_F(Foundation, TruncatedRawlogKeepsWhatWasProduced) {
  write_file(dir / "cut.rawlog", read_file(sena_rawlog()).substr(0, 100000));
  const auto r = run_cli({"run", (dir / "p.yaml").string(), "--var", "RAWLOG=" + (dir / "cut.rawlog").string(),
                          "--out", (dir / "cut").string(), "-q"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cut.rawlog: record "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  const std::string tum = read_file(dir / "cut/odometry.tum");
  EXPECT_GT(std::count(tum.begin(), tum.end(), '\n'), 50);
  EXPECT_NE(read_file(dir / "cut/metrics.json").find("\"error\""), std::string::npos);
}

TEST(Cli, BadFlagsExitTwoWithOneLine) {
  const auto r = run_cli({"run", "--no-such-flag"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(run_cli({"frobnicate"}).exit_code, 2);
  EXPECT_EQ(run_cli({"run", "/no/such/pipeline.yaml"}).exit_code, 2);
}

TEST(Cli, EvalOfAnEmptyTrajectoryIsAnErrorNotNull) {
  TempDir dir("eval_empty");
  write_file(dir / "empty.tum", "");
  write_file(dir / "two.tum", "1 0 0 0 0 0 0 1\n2 1 0 0 0 0 0 1\n");
  const auto est = run_cli({"eval", "--est", (dir / "empty.tum").string(), "--gt", (dir / "two.tum").string()});
  EXPECT_NE(est.exit_code, 0);
  EXPECT_NE(est.err.find("empty.tum: no pose in the estimated trajectory"), std::string::npos) << est.err;
  EXPECT_EQ(est.out, "");
  const auto gt = run_cli({"eval", "--est", (dir / "two.tum").string(), "--gt", (dir / "empty.tum").string()});
  EXPECT_NE(gt.exit_code, 0);
  EXPECT_NE(gt.err.find("no pose in the ground truth"), std::string::npos) << gt.err;
  const auto alone = run_cli({"eval", "--est", (dir / "two.tum").string()});
  EXPECT_NE(alone.exit_code, 0);
  EXPECT_NE(alone.err.find("give a ground truth"), std::string::npos) << alone.err;
}

TEST(Cli, CheckRefusesAnUnknownTransport) {
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_sim.yaml").string(), "--set", "transport=bogus://x",
                          "--check"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("transport 'bogus://x': expected memq://"), std::string::npos) << r.err;
}

TEST(Cli, TcpqWithNoServerIsAOneLineErrorNotAnAbort) {
  // LCM's own client retries and then aborts the process (select() on a
  // closed socket) when no server answers.
  const auto r = run_cli({"run", (share_dir() / "pipelines/slam_sim.yaml").string(), "--transport",
                          "tcpq://127.0.0.1:1", "--only", "sim", "-q"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("no LCM TCP server answers at 127.0.0.1:1"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Cli, HelpEverywhere) {
  for (const char* sub : {"run", "plugins"}) {
    const auto r = run_cli({sub, "--help"});
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST(Cli, PluginsListsEveryBuiltPlugin) {
  const auto r = run_cli({"plugins"});
  ASSERT_EQ(r.exit_code, 0);
  for (const char* name : {"rawlog_player", "lcm_log_player", "trajectory_writer"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  EXPECT_NE(r.out.find("[source]"), std::string::npos);
  const auto j = run_cli({"plugins", "rawlog_player", "--json"});
  EXPECT_NE(j.out.find("\"retime_period\""), std::string::npos);
  EXPECT_EQ(run_cli({"plugins", "rawlog_playr"}).exit_code, 1);
}
