#pragma once
// Command-line options shared by the commands that load a pipeline (run,
// batch): --set, --var, and loading + validation with the plugin registry.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "wallslam/pipeline.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::app {

struct PipelineOptions {
  std::string file;
  std::vector<std::string> sets;  // "node.key=value"
  std::vector<std::string> vars;  // "NAME=value"

  void add_to(CLI::App& cmd);
  core::Variables variables() const;  // throws InputError for a bad --var
  std::vector<core::Override> overrides() const;
  // Loads and validates; prints notes (dropped parameters) to stderr.
  core::PipelinePlan load(const core::Registry& registry) const;
};

// The plugin search path, each library loaded when the pipeline (or the
// command) first names one of its plugins.
core::Registry load_registry();
// Warns of the libraries that failed to load so far.
void warn_plugin_errors(const core::Registry& registry);

}  // namespace wallslam::app
