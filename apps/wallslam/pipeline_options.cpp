#include "pipeline_options.hpp"

#include <iostream>

namespace wallslam::app {

void PipelineOptions::add_to(CLI::App& cmd) {
  cmd.add_option("pipeline", file, "Pipeline YAML file")->required()->check(CLI::ExistingFile);
  cmd.add_option("--set", sets,
                 "Override: node.param=value, node.plugin=name, node.publishes.port=CHANNEL, "
                 "or seed=N / output_dir=DIR / transport=URL")
      ->take_all();
  cmd.add_option("--var", vars, "Variable for ${NAME} in the YAML: NAME=value (wins over the environment)")
      ->take_all();
}

core::Variables PipelineOptions::variables() const {
  core::Variables v;
  for (const auto& s : vars) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw core::InputError(core::SourceLocation("command line", 0, 0, "--var " + s),
                             "expected --var NAME=value");
    v.set(s.substr(0, eq), s.substr(eq + 1));
  }
  return v;
}

std::vector<core::Override> PipelineOptions::overrides() const {
  std::vector<core::Override> out;
  for (const auto& s : sets) out.push_back(core::Override::parse(s));
  return out;
}

namespace {

// The libraries that failed to load once the lookups are done, also when
// they end in an error (an unknown plugin may be one whose library failed).
struct PluginLoadWarnings {
  const core::Registry& registry;
  ~PluginLoadWarnings() { warn_plugin_errors(registry); }
};

}  // namespace

core::PipelinePlan PipelineOptions::load(const core::Registry& registry) const {
  const PluginLoadWarnings warnings{registry};
  const core::PipelineConfig config = core::load_pipeline(file, variables(), overrides());
  core::PipelinePlan plan = core::validate_pipeline(config, registry);
  for (const auto& note : plan.notes) std::cerr << "wallslam: note: " << note << "\n";
  return plan;
}

core::Registry load_registry() {
  core::Registry registry;
  registry.load_on_demand();
  return registry;
}

void warn_plugin_errors(const core::Registry& registry) {
  for (const auto& e : registry.errors()) std::cerr << "wallslam: warning: plugin not loaded: " << e << "\n";
}

}  // namespace wallslam::app
