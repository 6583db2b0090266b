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
  EXPECT_NE(r.err.find("wallslam batch: 100%, 2 of 2 runs, 1 failed"), std::string::npos) << r.err;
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

namespace {

// summary.csv without the columns that time the runs.
std::vector<std::string> untimed(const std::string& csv) {
  std::vector<std::vector<std::string>> cells;
  for (const auto& line : lines_of(csv)) {
    std::vector<std::string> row;
    std::stringstream in(line);
    for (std::string f; std::getline(in, f, ',');) row.push_back(f);
    cells.push_back(row);
  }
  std::vector<std::string> out;
  for (const auto& row : cells) {
    std::string kept;
    for (std::size_t i = 0; i < row.size() && i < cells[0].size(); ++i) {
      const std::string& name = cells[0][i];
      if (name == "wall_s" || name.find("real_time_factor") != std::string::npos) continue;
      kept += row[i] + ",";
    }
    out.push_back(kept);
  }
  return out;
}

std::vector<std::string> yard_batch(const TempDir& dir, const std::string& out, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"batch", (share_dir() / "pipelines/slam_sim.yaml").string(), "--seeds", "1-4",
                                   "--var", "WORLD=../worlds/test_yard.yaml", "--var",
                                   "ROUTE=../worlds/test_yard_route.yaml", "--set", "sim.duration=20", "--set",
                                   "slam.min_localised_share=0", "-o", (dir / out).string(), "-q", "-j", "2"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

}  // namespace

TEST(Batch, ThreeSlicesMergedAndADaskClusterGiveThePlainBatchsSummary) {
  TempDir dir("batch_merge");
  ASSERT_EQ(run_cli(yard_batch(dir, "plain", {})).exit_code, 0);
  for (const char* k : {"1", "2", "3"})
    ASSERT_EQ(run_cli(yard_batch(dir, std::string("slice") + k, {"--shard", std::string(k) + "/3"})).exit_code, 0);
  const auto merged = run_cli({"batch", "merge", (dir / "slice1").string(), (dir / "slice2").string(),
                               (dir / "slice3").string(), "-o", (dir / "merged").string()});
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(untimed(read_file(dir / "merged/summary.csv")), untimed(read_file(dir / "plain/summary.csv")));

  // The same batch, one Dask task per run on a LocalCluster of two workers.
  std::string command = "/usr/bin/python3 '" + (source_dir() / "scripts/dask_batch.py").string() + "' --workers 2 --cli '" +
                        WALLSLAM_CLI + "' --";
  auto args = yard_batch(dir, "dask", {});
  args.erase(args.begin());  // "batch"
  args.erase(args.end() - 3, args.end());  // -q -j 2: each task is one run
  for (const auto& a : args) command += " '" + a + "'";
  const auto dask = run_shell(command);
  ASSERT_EQ(dask.exit_code, 0) << dask.err;
  EXPECT_NE(dask.err.find("dask_batch: 4 of 4 runs ok"), std::string::npos) << dask.err;
  EXPECT_EQ(untimed(read_file(dir / "dask/summary.csv")), untimed(read_file(dir / "plain/summary.csv")));

  // A slice given twice overlaps itself.
  const auto twice = run_cli({"batch", "merge", (dir / "slice1").string(), (dir / "slice1").string(), "-o",
                              (dir / "bad").string()});
  EXPECT_NE(twice.exit_code, 0);
  EXPECT_NE(twice.err.find("slices overlap"), std::string::npos) << twice.err;
  // A file that is no batch summary says what was expected.
  write_file(dir / "other/summary.csv", "a,b\n1,2\n");
  const auto other = run_cli({"batch", "merge", (dir / "other").string(), "-o", (dir / "bad").string()});
  EXPECT_NE(other.exit_code, 0);
  EXPECT_NE(other.err.find("expected a batch summary with a `job` column"), std::string::npos) << other.err;
}
