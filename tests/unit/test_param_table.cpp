#include <gtest/gtest.h>

#include "slam_parameters.hpp"
#include "wallslam/param_table.hpp"

using namespace wallslam::core;

namespace {

enum class Mode { Fast, Careful };

struct DemoOptions {
  double gate = 13.8;
  int scans = 4;
  bool on = true;
  std::string file = "x.csv";
  std::string input = "in.log";
  std::vector<double> pose{1, 2, 3};
  Mode mode = Mode::Careful;
};

const ParamTable<DemoOptions>& demo_params() {
  static const auto table = ParamTable<DemoOptions>()
                                .add("gate", &DemoOptions::gate, "", "a gate")
                                .min(0.5)
                                .add("scans", &DemoOptions::scans, "scans", "a count")
                                .range(1, 10)
                                .add("on", &DemoOptions::on, "", "a switch")
                                .add("file", &DemoOptions::file, "", "a name")
                                .path("input", &DemoOptions::input, "an input file")
                                .add("pose", &DemoOptions::pose, "m", "a list")
                                .size(3)
                                .choice("mode", &DemoOptions::mode, {{"fast", Mode::Fast}, {"careful", Mode::Careful}},
                                        "a choice");
  return table;
}

}  // namespace

TEST(ParamTable, DeclaresTheStructsDefaultsWithUnitsAndLimits) {
  PluginSpec s("demo", PluginKind::Filter, "demo");
  demo_params().declare(s);
  ASSERT_EQ(s.param_names(), (std::vector<std::string>{"gate", "scans", "on", "file", "input", "pose", "mode"}));
  EXPECT_EQ(std::get<double>(s.find_param("gate")->default_value), 13.8);
  EXPECT_EQ(*s.find_param("gate")->min, 0.5);
  EXPECT_EQ(std::get<long long>(s.find_param("scans")->default_value), 4);
  EXPECT_EQ(*s.find_param("scans")->max, 10);
  EXPECT_EQ(s.find_param("scans")->unit, "scans");
  EXPECT_EQ(std::get<std::string>(s.find_param("file")->default_value), "x.csv");
  EXPECT_EQ(s.find_param("input")->type, ParamType::Path);
  EXPECT_EQ(*s.find_param("pose")->list_size, 3u);
  EXPECT_EQ(std::get<std::string>(s.find_param("mode")->default_value), "careful");
  EXPECT_EQ(s.find_param("mode")->choices, (std::vector<std::string>{"fast", "careful"}));
}

TEST(ParamTable, ReadsEveryBoundFieldBack) {
  Params p({{"gate", 2.5}, {"scans", 7LL}, {"on", false}, {"file", std::string("y.csv")}, {"input", std::string("b.log")},
            {"pose", std::vector<double>{4, 5, 6}}, {"mode", std::string("fast")}});
  const DemoOptions o = demo_params().read(p);
  EXPECT_EQ(o.gate, 2.5);
  EXPECT_EQ(o.scans, 7);
  EXPECT_FALSE(o.on);
  EXPECT_EQ(o.file, "y.csv");
  EXPECT_EQ(o.input, "b.log");
  EXPECT_EQ(o.pose, (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(o.mode, Mode::Fast);
}

TEST(ParamTable, BindingANameTwiceIsAProgrammingError) {
  EXPECT_THROW(ParamTable<DemoOptions>().add("gate", &DemoOptions::gate, "", "").add("gate", &DemoOptions::gate, "", ""),
               std::logic_error);
  EXPECT_THROW(ParamTable<DemoOptions>().min(1), std::logic_error);
}

// The filters' spec defaults are their options structs' defaults: what a
// pipeline gets and what code that builds the options directly gets agree.
TEST(ParamTable, SlamFilterDefaultsAreTheOptionsDefaults) {
  PluginSpec s("slam", PluginKind::Filter, "slam");
  wallslam::filters::wall_slam_params().declare(s);
  wallslam::filters::heading_bias_params().declare(s);
  const wallslam::filters::WallSlamOptions w;
  EXPECT_EQ(std::get<std::string>(s.find_param("init_method")->default_value), "full");
  EXPECT_EQ(w.init, wallslam::filters::InitMethod::Full);
  EXPECT_EQ(std::get<double>(s.find_param("alpha_noise_floor_deg")->default_value), w.alpha_noise_floor_deg);
  EXPECT_EQ(std::get<double>(s.find_param("landmark_bearing_floor_deg")->default_value), w.landmark_bearing_floor_deg);
  EXPECT_EQ(std::get<double>(s.find_param("heading_bias_max_deg_s")->default_value),
            wallslam::filters::HeadingBiasOptions{}.max_rate_deg_s);
  std::map<std::string, ParamValue> defaults;
  for (const auto& p : s.params) defaults[p.name] = p.default_value;
  const auto back = wallslam::filters::wall_slam_params().read(Params(defaults));
  EXPECT_EQ(back.gate_chi2, w.gate_chi2);
  EXPECT_EQ(back.init, w.init);
}
