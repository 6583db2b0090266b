// A pipeline split over several processes (udpm://, --only) gives the
// outputs of one process byte for byte, the map included; a process killed
// mid-run is noticed by the others, which write what they have and fail
// with a message saying what happened. Kills come once the source's
// progress has passed a point (not after a time), so a loaded machine gets
// the same verdict.

#include <gtest/gtest.h>

#include <unistd.h>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

const char* kSinks = "trajectory,map,scene,octomap";
const char* kFilters = "dead_reckoning,matcher,walls,endpoints,slam";

class SplitRuns : public ::testing::Test {
 protected:
  void SetUp() override {
    rawlog = (dir / "yard.rawlog").string();
    ASSERT_EQ(run_cli({"simulate", (share_dir() / "worlds/test_yard.yaml").string(), "--route",
                       (share_dir() / "worlds/test_yard_route.yaml").string(), "-o", rawlog, "-q"})
                  .exit_code,
              0);
    const auto one = run_cli({"run", (share_dir() / "pipelines/slam_rawlog.yaml").string(), "--var", "RAWLOG=" + rawlog,
                              "-o", (dir / "one").string(), "-q", "--no-timing"});
    ASSERT_EQ(one.exit_code, 0) << one.err;
  }

  // One `wallslam run --only NODES` on this test's own multicast group.
  std::string process(const std::string& out, const std::string& only, double peer_timeout, bool quiet = true) const {
    std::string cmd = "'" + cli().string() + "' run '" + (share_dir() / "pipelines/slam_rawlog.yaml").string() +
                      "' --var 'RAWLOG=" + rawlog + "' -o '" + (dir / out).string() + "' --no-timing --transport '" +
                      url + "' --peer-timeout " + std::to_string(peer_timeout) + " --only " + only;
    return cmd + (quiet ? " -q" : "");
  }

  void expect_same_as_one_process(const std::string& out) const {
    for (const char* f : {"slam.tum", "slam_cov.csv", "odometry.tum", "map.json", "map.png", "map.3Dscene", "octomap.bt"})
      EXPECT_EQ(read_file(dir / "one" / f), read_file(dir / out / f)) << f;
  }

  // The three processes in "killed", the one named `victim` (sinks,
  // filters or source) killed with SIGKILL once the source's progress has
  // reached 30 %; each one's stderr in progress.txt(.sinks, .filters).
  CommandResult killed_run(const std::string& victim) const {
    std::string cmd = process("killed", kSinks, 3) + " 2> '" + progress + ".sinks' & sinks=$!; " +
                      process("killed", kFilters, 3) + " 2> '" + progress + ".filters' & filters=$!; " +
                      process("killed", "source", 3, false) + " 2> '" + progress + "' & source=$!; " +
                      "for i in $(seq 1 6000); do grep -q 'wallslam: [3-9][0-9]%' '" + progress +
                      "' && break; kill -0 $source 2>/dev/null || break; sleep 0.05; done; kill -9 $" + victim + "; ";
    for (const char* p : {"sinks", "filters", "source"}) cmd += "wait $" + std::string(p) + "; echo " + p + "=$?; ";
    return run_shell(cmd);
  }

  TempDir dir{"split_runs"};
  const std::string progress = (dir / "progress.txt").string();
  std::string rawlog;
  // A port of this test process's own, so that tests running at once never
  // hear each other (on Linux a multicast socket hears every group on its
  // port, so the group alone would not keep them apart).
  const std::string url = "udpm://239.255.76.68:" + std::to_string(20000 + getpid() % 20000) + "?ttl=0";
};

// Prints each process's exit code on a line, in the order given; the last
// process is the source (the driver), run in the foreground.
std::string exit_codes_of(const std::vector<std::string>& background, const std::string& driver) {
  std::string cmd;
  for (std::size_t i = 0; i < background.size(); ++i) cmd += background[i] + " & p" + std::to_string(i) + "=$!; ";
  cmd += driver + "; d=$?; ";
  for (std::size_t i = 0; i < background.size(); ++i) cmd += "wait $p" + std::to_string(i) + "; echo $?; ";
  return cmd + "echo $d";
}

}  // namespace

TEST_F(SplitRuns, ThreeProcessesGiveTheOneProcessOutputs) {
  const auto r = run_shell(exit_codes_of({process("three", kSinks, 60), process("three", kFilters, 60)},
                                         process("three", "source", 60)));
  ASSERT_EQ(r.out, "0\n0\n0\n") << r.err;
  expect_same_as_one_process("three");
}

TEST_F(SplitRuns, FourProcessesGiveTheOneProcessOutputs) {
  const auto r = run_shell(exit_codes_of({process("four", kSinks, 60), process("four", "walls,endpoints,slam", 60),
                                          process("four", "dead_reckoning,matcher", 60)},
                                         process("four", "source", 60)));
  ASSERT_EQ(r.out, "0\n0\n0\n0\n") << r.err;
  expect_same_as_one_process("four");
}

TEST_F(SplitRuns, AKilledSinkProcessIsNoticedAndTheOthersWriteTheirs) {
  const auto r = killed_run("sinks");
  EXPECT_NE(r.out.find("sinks=137"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("source=1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("filters=1"), std::string::npos) << r.out;
  EXPECT_NE(read_file(progress).find("a peer process stopped answering"), std::string::npos) << read_file(progress);
  EXPECT_NE(read_file(progress + ".filters").find("the source process ended the run early"), std::string::npos)
      << read_file(progress + ".filters");
  // Both wrote their metrics, saying why the run failed.
  EXPECT_NE(read_file(dir / "killed" / "metrics.source.json").find("a peer process stopped answering"),
            std::string::npos);
  EXPECT_NE(read_file(dir / "killed" / "metrics.dead_reckoning+endpoints+matcher+slam+walls.json").find("ended the run early"),
            std::string::npos);
}

TEST_F(SplitRuns, AKilledSourceProcessIsNoticedAndTheOthersWriteTheirs) {
  const auto r = killed_run("source");
  EXPECT_NE(r.out.find("source=137"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sinks=1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("filters=1"), std::string::npos) << r.out;
  for (const char* side : {".sinks", ".filters"})
    EXPECT_NE(read_file(progress + side).find("no message from the source process"), std::string::npos)
        << read_file(progress + side);
  // What reached the sinks is written: the trajectories, the octomap.
  for (const char* f : {"odometry.tum", "slam.tum", "octomap.bt"})
    EXPECT_TRUE(std::filesystem::exists(dir / "killed" / f)) << f;
}
