#include <gtest/gtest.h>

#include "fake_plugins.hpp"
#include "test_support.hpp"
#include "wallslam/pipeline.hpp"

using namespace wallslam::core;
using wallslam::test::TempDir;
using wallslam::test::write_file;

namespace {

const char* kGood = R"(transport: memq://
output_dir: out
seed: 7
nodes:
  - name: source
    plugin: counting_source
    params: { count: 3 }
    publishes: { scan: SCAN }
  - name: slam
    plugin: relay
    params:
      gain: 2.0
      visible_map_max_walls: 30
    subscribes: { scan: SCAN }
    publishes: { pose: POSE }
  - name: sink
    plugin: recorder
    subscribes: { pose: POSE }
)";

struct Fixture : public ::testing::Test {
  TempDir dir{"pipeline"};
  Registry registry = wallslam::test::fake_registry();

  std::filesystem::path write(const std::string& text) {
    write_file(dir / "p.yaml", text);
    return dir / "p.yaml";
  }
  std::vector<std::string> errors(const std::string& text, const std::vector<Override>& o = {}) {
    try {
      validate_pipeline(load_pipeline(write(text), Variables(), o), registry);
    } catch (const PipelineErrors& e) {
      std::vector<std::string> v;
      for (const auto& x : e.errors()) v.emplace_back(x.what());
      return v;
    } catch (const InputError& e) {
      return {e.what()};
    }
    return {};
  }
  std::string one_error(const std::string& text, const std::vector<Override>& o = {}) {
    auto e = errors(text, o);
    EXPECT_EQ(e.size(), 1u);
    return e.empty() ? "" : e[0];
  }
  std::string file() const { return (dir / "p.yaml").string(); }
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

}  // namespace

TEST_F(Fixture, ValidPipelineBecomesTypedPlan) {
  const PipelinePlan plan = validate_pipeline(load_pipeline(write(kGood), Variables()), registry);
  ASSERT_EQ(plan.nodes.size(), 3u);
  EXPECT_EQ(plan.config.seed, 7u);
  const NodePlan* slam = plan.find("slam");
  ASSERT_TRUE(slam);
  EXPECT_DOUBLE_EQ(slam->params.get_double("gain"), 2.0);
  EXPECT_EQ(slam->params.get_int("visible_map_max_walls"), 30);
  EXPECT_EQ(slam->params.get_string("mode"), "fast");  // default filled in
  EXPECT_EQ(slam->wiring.subscribes.at("scan"), "SCAN");
}

TEST_F(Fixture, OverridesChangeParamsPluginsAndTopLevel) {
  const PipelinePlan plan = validate_pipeline(
      load_pipeline(write(kGood), Variables(),
                    {Override::parse("slam.gain=0.5"), Override::parse("slam.params.mode=slow"),
                     Override::parse("seed=11"), Override::parse("source.count=9")}),
      registry);
  EXPECT_DOUBLE_EQ(plan.find("slam")->params.get_double("gain"), 0.5);
  EXPECT_EQ(plan.find("slam")->params.get_string("mode"), "slow");
  EXPECT_EQ(plan.find("source")->params.get_int("count"), 9);
  EXPECT_EQ(plan.config.seed, 11u);
}

TEST_F(Fixture, SwappingThePluginDropsItsOwnParamsWithANote) {
  // recorder has none of relay's parameters: they are dropped, not errors.
  std::string text = replace(kGood, "    publishes: { pose: POSE }\n  - name: sink", "  - name: sink");
  text = replace(text, "subscribes: { pose: POSE }", "subscribes: { scan: SCAN }");
  const PipelinePlan plan = validate_pipeline(
      load_pipeline(write(text), Variables(), {Override::parse("slam.plugin=recorder")}), registry);
  EXPECT_EQ(plan.find("slam")->plugin->spec.name, "recorder");
  ASSERT_EQ(plan.notes.size(), 2u);
  EXPECT_NE(plan.notes[0].find("parameter 'gain' of relay dropped"), std::string::npos);
}

TEST_F(Fixture, MisspelledParameterNamesFileLineAndSuggestion) {
  const std::string msg = one_error(replace(kGood, "visible_map_max_walls: 30", "visible_map_max_wals: 30"));
  EXPECT_EQ(msg, file() + ":13:7: nodes[1] (slam).params.visible_map_max_wals: unknown parameter of "
                          "plugin 'relay' (did you mean 'visible_map_max_walls'?)");
}

TEST_F(Fixture, AStringWithASyntaxOfItsOwnIsParsedByValidation) {
  EXPECT_EQ(one_error(replace(kGood, "gain: 2.0", "pair: abc")),
            file() + ":12:13: nodes[1] (slam).params.pair: 'abc' is not NAME,NAME");
  EXPECT_TRUE(errors(replace(kGood, "gain: 2.0", "pair: x,y")).empty());
  // From the command line too.
  EXPECT_EQ(one_error(kGood, {Override::parse("slam.params.pair=a,b,c")}),
            "command line: --set slam.params.pair=a,b,c: nodes[1] (slam).params.pair: 'a,b,c' is not NAME,NAME");
}

TEST_F(Fixture, MistypedParameter) {
  EXPECT_EQ(one_error(replace(kGood, "gain: 2.0", "gain: fast")),
            file() + ":12:13: nodes[1] (slam).params.gain: expected a number, got 'fast'");
  EXPECT_EQ(one_error(replace(kGood, "count: 3", "count: 2.5")),
            file() + ":7:22: nodes[0] (source).params.count: expected an integer, got '2.5'");
}

TEST_F(Fixture, OutOfRangeAndBadChoice) {
  EXPECT_EQ(one_error(replace(kGood, "gain: 2.0", "gain: -1")),
            file() + ":12:13: nodes[1] (slam).params.gain: -1 is out of range, expected >= 0");
  EXPECT_EQ(one_error(replace(kGood, "gain: 2.0", "mode: fats")),
            file() + ":12:13: nodes[1] (slam).params.mode: 'fats' is not one of fast, slow (did you mean 'fast'?)");
}

TEST_F(Fixture, UnknownPluginSuggests) {
  EXPECT_EQ(one_error(replace(kGood, "plugin: relay", "plugin: rellay")),
            file() + ":10:13: nodes[1] (slam).plugin: unknown plugin 'rellay' (did you mean 'relay'?); "
                     "`wallslam plugins` lists them");
}

TEST_F(Fixture, SubscribedChannelNobodyPublishes) {
  EXPECT_EQ(one_error(replace(kGood, "subscribes: { pose: POSE }", "subscribes: { pose: POSES }")),
            file() + ":18:25: subscribes sink.pose: channel 'POSES' is not published by any node");
}

TEST_F(Fixture, ChannelWithTwoMessageTypes) {
  // relay's pose output onto the scan channel.
  const auto e = errors(replace(kGood, "publishes: { pose: POSE }", "publishes: { pose: SCAN }"));
  ASSERT_GE(e.size(), 1u);
  bool found = false;
  for (const auto& m : e)
    found = found || m.find("channel 'SCAN' would carry two message types: laser_scan_t from "
                            "source.scan and pose_t at slam.pose") != std::string::npos;
  EXPECT_TRUE(found) << e[0];
}

TEST_F(Fixture, UnknownPortAndUnwiredRequiredInput) {
  const auto e = errors(replace(kGood, "subscribes: { scan: SCAN }", "subscribes: { scna: SCAN }"));
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], file() + ":14:19: nodes[1] (slam).subscribes.scna: plugin 'relay' has no input port "
                           "'scna' (did you mean 'scan'?)");
  EXPECT_EQ(e[1], file() + ":9:5: nodes[1] (slam).subscribes: required input 'scan' (laser_scan_t) is not wired");
}

TEST_F(Fixture, StructuralErrors) {
  EXPECT_EQ(one_error(replace(kGood, "seed: 7", "sed: 7")),
            file() + ":3:1: pipeline.sed: unknown key (did you mean 'seed'?)");
  EXPECT_EQ(one_error(replace(kGood, "  - name: sink", "  - name: slam")),
            file() + ":16:11: nodes[2] (slam).name: a node named 'slam' already exists");
  EXPECT_EQ(one_error(replace(kGood, "    params: { count: 3 }", "    parms: { count: 3 }")),
            file() + ":7:5: nodes[0] (source).parms: unknown key (did you mean 'params'?)");
}

TEST_F(Fixture, BadOverrides) {
  EXPECT_EQ(one_error(kGood, {Override::parse("slma.gain=1")}),
            "command line: --set slma.gain=1: no node named 'slma' (did you mean 'slam'?)");
  EXPECT_EQ(one_error(kGood, {Override::parse("slam.gian=1")}),
            "command line: --set slam.gian=1: nodes[1] (slam).params.gian: unknown parameter of plugin "
            "'relay' (did you mean 'gain'?)");
  EXPECT_THROW(Override::parse("novalue"), InputError);
}

TEST_F(Fixture, ANodeThatReadsItsOwnOutputIsRefused) {
  // The relay's pose output wired back into one of its inputs.
  const auto e = errors(replace(kGood, "subscribes: { scan: SCAN }\n    publishes: { pose: POSE }",
                                "subscribes: { scan: SCAN, odometry: POSE }\n    publishes: { pose: POSE }"));
  bool named = false;
  for (const auto& m : e)
    named |= m.find("slam.odometry: channel 'POSE' is written by the same node (slam.pose)") != std::string::npos;
  EXPECT_TRUE(named) << ::testing::PrintToString(e);
}

TEST_F(Fixture, AThreadOfItsOwnIsForNodesThatPublishNothing) {
  const PipelinePlan plan = validate_pipeline(
      load_pipeline(write(replace(kGood, "plugin: recorder\n", "plugin: recorder\n    thread: true\n")), Variables(), {}),
      registry);
  EXPECT_TRUE(plan.find("sink")->own_thread);
  EXPECT_FALSE(plan.find("slam")->own_thread);
  // The relay publishes its pose: its sends would come at the thread's moments.
  EXPECT_EQ(one_error(replace(kGood, "plugin: relay\n", "plugin: relay\n    thread: true\n")),
            file() + ":11:13: nodes[1] (slam).thread: a thread of its own is for nodes that publish nothing "
                     "(sinks); this one publishes 'pose'");
  EXPECT_NE(one_error(replace(kGood, "plugin: recorder\n", "plugin: recorder\n    thread: maybe\n"))
                .find("nodes[2] (sink).thread: expected true or false"),
            std::string::npos);
  // And from the command line.
  const PipelinePlan set = validate_pipeline(load_pipeline(write(kGood), Variables(), {Override::parse("sink.thread=true")}), registry);
  EXPECT_TRUE(set.find("sink")->own_thread);
}
