// `make install` (cmake --install): the installed wallslam is found on PATH,
// finds its plugins and its share/ data, and runs a shipped pipeline from
// the install tree alone.

#include <gtest/gtest.h>

#include "test_support.hpp"

using namespace wallslam::test;

TEST(Install, TheInstalledCliIsOnPathAndRunsAShippedPipeline) {
  TempDir dir("install");
  const auto prefix = dir / "prefix";
  const auto install =
      run_shell("cmake --install '" WALLSLAM_BINARY_DIR "' --prefix '" + prefix.string() + "' > /dev/null");
  ASSERT_EQ(install.exit_code, 0) << install.err;
  // A shell whose PATH has the prefix's bin/ and the system's, nothing of
  // the build tree.
  const std::string env = "env -i HOME='" + dir.path().string() + "' PATH='" + (prefix / "bin").string() + ":/usr/bin:/bin' ";
  const auto which = run_shell(env + "sh -c 'command -v wallslam'");
  ASSERT_EQ(which.exit_code, 0);
  EXPECT_EQ(which.out, (prefix / "bin" / "wallslam").string() + "\n");
  const auto plugins = run_shell(env + "wallslam plugins");
  ASSERT_EQ(plugins.exit_code, 0) << plugins.err;
  for (const char* p : {"simulator", "cekf", "hough_walls", "map_writer", "graph"})
    EXPECT_NE(plugins.out.find(std::string(p) + "  ["), std::string::npos) << p;
  const auto share = prefix / "share" / "wallslam";
  const auto run = run_shell(env + "wallslam run '" + (share / "pipelines/slam_sim.yaml").string() +
                             "' --var WORLD=../worlds/test_yard.yaml --var ROUTE=../worlds/test_yard_route.yaml "
                             "--max-seconds 30 -q -o '" + (dir / "out").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* f : {"slam.tum", "map.png", "metrics.json"}) EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
}
