// `wallslam batch`: a run per input and seed, a row per run in
// summary.csv, slices for many machines, and what it prints off a terminal.

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

// The runs a batch would start (its --dry-run command lines).
std::vector<std::string> planned(const TempDir& dir, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"batch", (share_dir() / "pipelines/slam_sim.yaml").string(), "--seeds", "1-7",
                                   "-o", (dir / "out").string(), "--dry-run"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return lines_of(r.out);
}

}  // namespace

TEST(Batch, AMissingInputFailsItsOwnRowAndTheOthersRun) {
  TempDir dir("batch_missing_input");
  ASSERT_EQ(run_cli({"simulate", (share_dir() / "worlds/test_yard.yaml").string(), "--route",
                     (share_dir() / "worlds/test_yard_route.yaml").string(), "-o", (dir / "yard.rawlog").string(),
                     "--duration", "10", "-q"})
                .exit_code,
            0);
  const auto r = run_cli({"batch", (share_dir() / "pipelines/slam_rawlog.yaml").string(),
                          (dir / "yard.rawlog").string(), (dir / "absent.rawlog").string(), "-o",
                          (dir / "out").string(), "--set", "slam.params.min_localised_share=0"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("absent: no such input file"), std::string::npos) << r.err;
  // Off a terminal: plain lines, no bar redrawn with carriage returns.
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("wallslam batch: 2/2 runs, 1 failed"), std::string::npos) << r.err;
  const auto rows = lines_of(read_file(dir / "out/summary.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NE(rows[1].find(",ok,"), std::string::npos) << rows[1];
  EXPECT_NE(rows[2].find("failed: no such input file"), std::string::npos) << rows[2];
}

TEST(Batch, ShardsAreDisjointSlicesThatCoverTheBatch) {
  TempDir dir("batch_shards");
  const auto whole = planned(dir, {});
  ASSERT_EQ(whole.size(), 7u);
  std::vector<std::string> together;
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const auto slice = planned(dir, {"--shard", shard});
    EXPECT_GE(slice.size(), 2u);
    together.insert(together.end(), slice.begin(), slice.end());
  }
  std::sort(together.begin(), together.end());
  auto sorted = whole;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(together, sorted);  // each run in exactly one slice
}

TEST(Batch, ABadShardIsRefusedWithWhatWasExpected) {
  TempDir dir("batch_bad_shard");
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "2/3x"}) {
    const auto r = run_cli({"batch", (share_dir() / "pipelines/slam_sim.yaml").string(), "--seeds", "1-3", "-o",
                            (dir / "out").string(), "--dry-run", "--shard", bad});
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.err.find("expected K/N with 1 <= K <= N"), std::string::npos) << bad << ": " << r.err;
  }
}
