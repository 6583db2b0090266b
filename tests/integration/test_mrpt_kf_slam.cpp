// Against MRPT: the ekf plugin and MRPT's own kf-slam app on MRPT's
// range-bearing demo (scripts/compare_kf_slam.sh runs both): wallslam's path
// and landmark errors against the shipped ground truth are within 10 % of
// MRPT's, or better.

#include <gtest/gtest.h>

#include <sstream>

#include "test_support.hpp"

using namespace wallslam::test;

namespace {

struct Row {
  double path_ate = 0, path_max = 0, landmark_mean = 0, seconds = 0;
};

// The numbers of the table row starting with `label`.
Row row(const std::string& table, const std::string& label) {
  std::istringstream in(table);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(label, 0) == 0) {
      std::istringstream fields(line.substr(label.size()));
      Row r;
      fields >> r.path_ate >> r.path_max >> r.landmark_mean >> r.seconds;
      return r;
    }
  ADD_FAILURE() << "no row '" << label << "' in:\n" << table;
  return {};
}

}  // namespace

TEST(MrptKfSlam, EkfIsAsAccurateAsMrptKfSlamOnItsDemo) {
  if (!std::filesystem::exists(mrpt_datasets_dir() / "kf-slam_demo.rawlog") ||
      run_shell("command -v kf-slam").exit_code != 0)
    GTEST_SKIP() << "mrpt-apps / mrpt-common not installed";
  TempDir dir("kf_slam_compare");
  const auto r = run_shell((source_dir() / "scripts/compare_kf_slam.sh").string() + " " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Row mrpt = row(r.out, "MRPT kf-slam (2-D)");
  const Row ours = row(r.out, "wallslam ekf");
  EXPECT_GT(mrpt.path_ate, 0);
  EXPECT_LE(ours.path_ate, 1.1 * mrpt.path_ate) << r.out;
  EXPECT_LE(ours.landmark_mean, 1.1 * mrpt.landmark_mean) << r.out;
  EXPECT_LT(ours.path_ate, 0.02);  // centimetres on a 40 m run
}
