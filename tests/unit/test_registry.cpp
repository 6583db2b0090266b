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

TEST(Registry, OnDemandLoadsOnlyTheLibraryOfAPluginAskedFor) {
  Registry r;
  r.load_on_demand();
  EXPECT_EQ(r.libraries_loaded(), 0u);
  const RegisteredPlugin* p = r.find("cekf");
  ASSERT_TRUE(p);
  EXPECT_NE(p->library.find("wallslam_plugin_cekf.so"), std::string::npos);
  EXPECT_EQ(r.libraries_loaded(), 1u);
  // Asked again: no library more.
  EXPECT_EQ(r.find("cekf"), p);
  EXPECT_EQ(r.libraries_loaded(), 1u);
  // A name no library is named after: every library, then nothing found.
  EXPECT_EQ(r.find("no_such_plugin"), nullptr);
  EXPECT_GE(r.libraries_loaded(), 10u);
  EXPECT_TRUE(r.errors().empty()) << r.errors().front();
  // The same plugins as loading everything at once.
  Registry all;
  all.load_default_locations();
  EXPECT_EQ(r.names(), all.names());
}

TEST(Registry, OnDemandListsEveryPlugin) {
  Registry r;
  r.load_on_demand();
  Registry all;
  all.load_default_locations();
  EXPECT_EQ(r.plugins().size(), all.plugins().size());
  EXPECT_GE(r.names().size(), 10u);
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
