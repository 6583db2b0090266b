// Every number a user can set has a documented valid range, checked before
// the run: `wallslam plugins` shows it, and a value outside it (or not a
// finite number) is a one-line error naming the node, the parameter and the
// range.

#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace wallslam::test;

TEST(ParameterRanges, EveryNumericParameterOfEveryPluginHasARangeHoldingItsDefault) {
  const auto r = run_cli({"plugins", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plugins = nlohmann::json::parse(r.out);
  int checked = 0;
  for (const auto& p : plugins)
    for (const auto& q : p["params"]) {
      const std::string type = q["type"], name = p["name"].get<std::string>() + "." + q["name"].get<std::string>();
      if (type != "int" && type != "double" && type != "list<double>") continue;
      ++checked;
      ASSERT_TRUE(q.contains("min") && q.contains("max")) << name << " has no range";
      EXPECT_LE(q["min"].get<double>(), q["max"].get<double>()) << name;
      if (type == "list<double>") continue;
      const double v = std::stod(q["default"].get<std::string>());
      EXPECT_GE(v, q["min"].get<double>()) << name;
      EXPECT_LE(v, q["max"].get<double>()) << name;
    }
  EXPECT_GT(checked, 200);
}

TEST(ParameterRanges, AValueOutsideItsRangeIsRefusedBeforeTheRun) {
  const std::string pipeline = (share_dir() / "pipelines/slam_sim.yaml").string();
  // Once costly: an unbounded variance took gigabytes, an unbounded window
  // overflowed an int.
  const auto too_big = run_cli({"run", pipeline, "--check", "--set", "dead_reckoning.params.turn_sharp=1e8"});
  EXPECT_EQ(too_big.exit_code, 1);
  EXPECT_NE(too_big.err.find("(dead_reckoning).params.turn_sharp: 100000000 is out of range, expected between 0 and "
                             "100"),
            std::string::npos)
      << too_big.err;
  EXPECT_EQ(std::count(too_big.err.begin(), too_big.err.end(), '\n'), 1) << too_big.err;
  const auto window = run_cli({"run", pipeline, "--check", "--set", "walls.params.track_alpha_window_deg=1e6"});
  EXPECT_EQ(window.exit_code, 1);
  EXPECT_NE(window.err.find("expected between 0.1 and 90"), std::string::npos) << window.err;
  const auto nan = run_cli({"run", pipeline, "--check", "--set", "slam.params.gate_chi2=.nan"});
  EXPECT_EQ(nan.exit_code, 1);
  EXPECT_NE(nan.err.find("(slam).params.gate_chi2"), std::string::npos) << nan.err;
  const auto list = run_cli({"run", pipeline, "--check", "--set", "slam.params.initial_sigma=[0, 0, -1]"});
  EXPECT_EQ(list.exit_code, 1);
  EXPECT_NE(list.err.find("-1 is out of range, expected between 0 and 10000"), std::string::npos) << list.err;
}
