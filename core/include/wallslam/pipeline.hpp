#pragma once
// A pipeline: which plugins run as which nodes, with which parameters, wired
// to which channels. Loaded from YAML with file:line kept everywhere, changed
// by --set overrides, and validated against the registry before anything runs.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallslam/config.hpp"
#include "wallslam/plugin.hpp"
#include "wallslam/registry.hpp"
#include "wallslam/robot.hpp"

namespace wallslam::core {

struct NodeConfig {
  std::string name;
  std::string plugin;
  std::string plugin_in_file;  // before a --set node.plugin=... override
  ConfigNode params;           // map (possibly empty)
  ConfigNode publishes;        // map port -> channel
  ConfigNode subscribes;       // map port -> channel
  SourceLocation location;
  SourceLocation plugin_location;  // where the plugin name was written
  std::string key_path;        // "nodes[2] (slam)"
  bool own_thread = false;     // `thread: true`: its handlers on a thread of its own
  SourceLocation thread_location;
};

struct PipelineConfig {
  std::filesystem::path file;
  ConfigNode root;
  std::string transport = "memq://";
  std::string output_dir = "out";
  uint64_t seed = 0;
  ConfigNode robot;  // null when absent
  std::vector<NodeConfig> nodes;
};

// One `--set key=value`: "node.param=value", "node.plugin=name", or a
// top-level "seed=3" / "output_dir=..." / "transport=...".
struct Override {
  std::string key;
  std::string value;
  static Override parse(const std::string& text);  // throws InputError
};

// Several input errors found at once; what() joins them one per line.
class PipelineErrors : public std::runtime_error {
 public:
  explicit PipelineErrors(std::vector<InputError> errors);
  const std::vector<InputError>& errors() const { return errors_; }

 private:
  std::vector<InputError> errors_;
};

PipelineConfig load_pipeline(const std::filesystem::path& file, const Variables& vars,
                             const std::vector<Override>& overrides = {});

// The validated, typed form the runner executes.
struct NodePlan {
  std::string name;
  const RegisteredPlugin* plugin = nullptr;
  Params params;
  NodeContext::Wiring wiring;
  bool own_thread = false;
};

struct PipelinePlan {
  PipelineConfig config;
  RobotModel robot;
  std::vector<NodePlan> nodes;
  std::vector<std::string> notes;  // things worth telling the user (dropped params ...)
  const NodePlan* find(const std::string& node) const;
};

// Throws PipelineErrors listing every problem: unknown plugin, unknown or
// mistyped parameter, unknown port, unwired required port, a subscribed
// channel nobody publishes, a channel carrying two message types.
PipelinePlan validate_pipeline(const PipelineConfig& config, const Registry& registry);

}  // namespace wallslam::core
