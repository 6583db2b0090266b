#include <gtest/gtest.h>

#include "fake_plugins.hpp"
#include "test_support.hpp"
#include "wallslam/registry.hpp"

using namespace wallslam::core;

TEST(Registry, FirstRegistrationWins) {
  Registry r;
  register_plugin_classes<wallslam::test::Relay>(r);
  PluginSpec other("relay", PluginKind::Sink, "impostor");
  r.add(other, nullptr);
  ASSERT_TRUE(r.find("relay"));
  EXPECT_EQ(r.find("relay")->spec.summary, "scan -> pose");
}

TEST(Registry, ListsByKindThenName) {
  Registry r = wallslam::test::fake_registry();
  std::vector<std::string> names;
  for (const auto* p : r.plugins()) names.push_back(p->spec.name);
  EXPECT_EQ(names, (std::vector<std::string>{"counting_source", "relay", "recorder"}));
}

TEST(Registry, LoadsThePluginLibrariesOfTheBuild) {
  Registry r;
  const int loaded = r.load_directory(std::filesystem::path(WALLSLAM_BINARY_DIR) / "lib/wallslam/plugins");
  EXPECT_GE(loaded, 3);
  EXPECT_TRUE(r.errors().empty()) << r.errors().front();
  for (const char* name : {"rawlog_player", "lcm_log_player", "trajectory_writer"}) {
    const RegisteredPlugin* p = r.find(name);
    ASSERT_TRUE(p) << name;
    EXPECT_NE(p->library.find("wallslam_plugin_"), std::string::npos);
    EXPECT_FALSE(p->spec.summary.empty());
  }
  EXPECT_EQ(r.find("rawlog_player")->spec.kind, PluginKind::Source);
}

TEST(Registry, DefaultLocationsStartWithThePluginPathVariable) {
  setenv("WALLSLAM_PLUGIN_PATH", "/nonexistent/a:/nonexistent/b", 1);
  Registry r;
  const auto dirs = r.default_locations();
  unsetenv("WALLSLAM_PLUGIN_PATH");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], "/nonexistent/a");
  EXPECT_EQ(dirs[1], "/nonexistent/b");
  EXPECT_EQ(dirs[2].filename(), "plugins");
}

TEST(Registry, MissingDirectoryLoadsNothing) {
  Registry r;
  EXPECT_EQ(r.load_directory("/nonexistent/plugins"), 0);
}
