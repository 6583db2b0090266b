#include <gtest/gtest.h>

#include "test_support.hpp"
#include "wallslam/config.hpp"
#include "wallslam/robot.hpp"

using namespace wallslam::core;
using wallslam::test::TempDir;
using wallslam::test::write_file;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, SubstitutesVariablesWithDefaults) {
  Variables vars;
  vars.set("A", "alpha");
  const SourceLocation here("f.yaml", 3);
  EXPECT_EQ(substitute_variables("x: ${A}", vars, here), "x: alpha");
  EXPECT_EQ(substitute_variables("x: ${UNSET_WALLSLAM_VAR|fallback}", vars, here), "x: fallback");
  EXPECT_EQ(substitute_variables("x: ${UNSET_WALLSLAM_VAR|${A}}/y", vars, here), "x: alpha/y");
  EXPECT_EQ(substitute_variables("x: ${UNSET_WALLSLAM_VAR|}", vars, here), "x: ");
}

TEST(Config, LeavesCommentsAlone) {
  Variables vars;
  EXPECT_EQ(substitute_variables("x: 1  # use ${NOT_SET} here", vars, SourceLocation("f", 1)),
            "x: 1  # use ${NOT_SET} here");
  EXPECT_EQ(substitute_variables("x: \"a # b\"", vars, SourceLocation("f", 1)), "x: \"a # b\"");
}

TEST(Config, UnsetVariableNamesFileAndLine) {
  Variables vars;
  const std::string msg =
      error_of([&] { substitute_variables("file: ${NOT_SET_ANYWHERE}", vars, SourceLocation("p.yaml", 7)); });
  EXPECT_EQ(msg.rfind("p.yaml:7: variable NOT_SET_ANYWHERE is not set", 0), 0u) << msg;
  EXPECT_NE(error_of([&] { substitute_variables("x: ${A", vars, SourceLocation("p.yaml", 2)); })
                .find("p.yaml:2: unterminated variable reference"),
            std::string::npos);
}

TEST(Config, EnvironmentIsUsed) {
  setenv("WALLSLAM_TEST_ENV_VAR", "from_env", 1);
  Variables vars;
  EXPECT_EQ(substitute_variables("${WALLSLAM_TEST_ENV_VAR}", vars, SourceLocation("f", 1)), "from_env");
  vars.set("WALLSLAM_TEST_ENV_VAR", "explicit");
  EXPECT_EQ(substitute_variables("${WALLSLAM_TEST_ENV_VAR}", vars, SourceLocation("f", 1)), "explicit");
}

TEST(Config, TreeKeepsLinesOfKeysAndValues) {
  Variables vars;
  const ConfigNode root = load_config_text("a: 1\nb:\n  c: [1, 2]\n  d: text\n", "t.yaml", vars);
  ASSERT_TRUE(root.is_map());
  EXPECT_EQ(root.at("a").location().line, 1);
  EXPECT_EQ(root.key_location("b").line, 2);
  const ConfigNode& b = root.at("b");
  EXPECT_EQ(b.at("c").as_double_list("b.c"), (std::vector<double>{1, 2}));
  EXPECT_EQ(b.at("d").location().line, 4);
  EXPECT_EQ(b.at("d").location().file, "t.yaml");
}

TEST(Config, IncludeLoadsRelativeFileWithItsOwnLines) {
  TempDir dir("config_include");
  write_file(dir / "robots/r.yaml", "name: r2\n\nlaser:\n  beams: 181\n");
  write_file(dir / "pipelines/p.yaml", "robot: $include{../robots/r.yaml}\nseed: 3\n");
  const ConfigNode root = load_config_file(dir / "pipelines/p.yaml", Variables());
  const ConfigNode& robot = root.at("robot");
  EXPECT_EQ(robot.at("name").text(), "r2");
  EXPECT_EQ(robot.at("laser").at("beams").location().line, 4);
  EXPECT_NE(robot.at("laser").at("beams").location().file.find("r.yaml"), std::string::npos);
}

TEST(Config, IncludeCycleIsAnError) {
  TempDir dir("config_cycle");
  write_file(dir / "a.yaml", "x: $include{b.yaml}\n");
  write_file(dir / "b.yaml", "y: $include{a.yaml}\n");
  EXPECT_NE(error_of([&] { load_config_file(dir / "a.yaml", Variables()); }).find("includes itself"),
            std::string::npos);
}

TEST(Config, MissingIncludeNamesTheIncludingLine) {
  TempDir dir("config_missing_include");
  write_file(dir / "a.yaml", "x: 1\nrobot: $include{nope.yaml}\n");
  const std::string msg = error_of([&] { load_config_file(dir / "a.yaml", Variables()); });
  EXPECT_NE(msg.find("a.yaml:2:8: cannot read file"), std::string::npos) << msg;
}

TEST(Config, InvalidYamlNamesTheLine) {
  const std::string msg = error_of([] { load_config_text("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml", Variables()); });
  EXPECT_EQ(msg.rfind("bad.yaml:", 0), 0u) << msg;
  EXPECT_NE(msg.find("invalid YAML"), std::string::npos);
}

TEST(Config, DuplicateKeyIsAnError) {
  const std::string msg = error_of([] { load_config_text("a: 1\na: 2\n", "dup.yaml", Variables()); });
  EXPECT_NE(msg.find("dup.yaml:2:1: key 'a' appears twice"), std::string::npos) << msg;
}

TEST(Config, TypedAccessorsReject) {
  const ConfigNode root = load_config_text("n: abc\nq: \"12\"\nb: maybe\n", "t.yaml", Variables());
  EXPECT_NE(error_of([&] { root.at("n").as_double("n"); }).find("t.yaml:1:4: n: expected a number, got 'abc'"),
            std::string::npos);
  // Quoted scalars are strings, whatever they look like.
  EXPECT_NE(error_of([&] { root.at("q").as_int("q"); }).find("expected an integer"), std::string::npos);
  EXPECT_NE(error_of([&] { root.at("b").as_bool("b"); }).find("expected true or false"), std::string::npos);
}

TEST(Config, RequireOnlySuggests) {
  const ConfigNode root = load_config_text("trasnport: memq://\n", "t.yaml", Variables());
  const std::string msg = error_of([&] { root.require_only({"transport", "nodes"}, "pipeline"); });
  EXPECT_EQ(msg, "t.yaml:1:1: pipeline.trasnport: unknown key (did you mean 'transport'?)");
}

TEST(Robot, LaserValuesOutsideTheirRangeAreRefusedWhereTheyStand) {
  const auto robot_error = [](const std::string& laser) {
    return error_of([&] { RobotModel::from_config(load_config_text("laser: " + laser + "\n", "r.yaml", Variables())); });
  };
  EXPECT_EQ(robot_error("{ beams: 181, fov_deg: 180, range_min: 0.1, range_max: 30 }"), "");
  EXPECT_NE(robot_error("{ beams: 10000000 }").find("robot.laser.beams: must be <= 100000"), std::string::npos);
  EXPECT_NE(robot_error("{ fov_deg: 0 }").find("laser.fov_deg: must be > 0"), std::string::npos);
  EXPECT_NE(robot_error("{ fov_deg: 720 }").find("must be <= 360"), std::string::npos);
  EXPECT_NE(robot_error("{ range_min: 40, range_max: 30 }").find("range_min must be below range_max"),
            std::string::npos);
  EXPECT_NE(robot_error("{ range_max: .inf }").find("expected a number"), std::string::npos);
  EXPECT_NE(robot_error("{ beams: 10000000 }").find("r.yaml:1"), std::string::npos);  // where it stands
}

TEST(Config, AnAliasBombIsRefusedNotExpanded) {
  // Nine levels of ten aliases each: a billion values if expanded.
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += prev + (k < 9 ? ", " : "]\n");
  }
  try {
    load_config_text(text, "bomb.yaml", Variables());
    FAIL() << "the alias bomb was expanded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bomb.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("aliases"), std::string::npos) << e.what();
  }
}

TEST(Config, AFewAliasesAreExpandedAsUsual) {
  const ConfigNode n = load_config_text("base: &b { x: 1 }\ncopy: *b\n", "a.yaml", Variables());
  EXPECT_EQ(n.find("copy")->find("x")->text(), "1");
}

TEST(Config, NestingDeeperThanAnyConfigIsRefused) {
  const std::string text = "x: " + std::string(100, '[') + std::string(100, ']') + "\n";
  try {
    load_config_text(text, "deep.yaml", Variables());
    FAIL() << "accepted 100 levels";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deep.yaml:"), std::string::npos) << e.what();
  }
}

TEST(Config, AnIncludeOfADeviceIsRefusedNotReadForEver) {
  try {
    load_config_text("robot: $include{/dev/zero}\n", "p.yaml", Variables());
    FAIL() << "included /dev/zero";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}
