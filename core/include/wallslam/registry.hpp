#pragma once
// The one place plugins are known by name. Plugins arrive from shared
// libraries found on the plugin search path; each library exports a single
// entry, wallslam_plugin_register(), that adds its specs and factories.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "wallslam/plugin.hpp"

namespace wallslam::core {

// Bumped whenever the plugin API changes incompatibly.
constexpr int kPluginAbiVersion = 1;

struct RegisteredPlugin {
  PluginSpec spec;
  NodeFactory factory;
  std::string library;  // file it came from ("" for built-ins)
};

class Registry {
 public:
  // Adds a plugin; a second plugin of the same name is ignored with a
  // warning (the first directory on the search path wins).
  void add(PluginSpec spec, NodeFactory factory);

  const RegisteredPlugin* find(const std::string& name) const;
  std::vector<const RegisteredPlugin*> plugins() const;  // by kind, then name
  std::vector<std::string> names() const;

  // Loads every wallslam_plugin_*.so in `dir` in file-name order; returns
  // how many libraries loaded. Libraries that fail are reported in errors().
  int load_directory(const std::filesystem::path& dir);
  // WALLSLAM_PLUGIN_PATH (colon-separated, first wins), then the plugin
  // folder next to the running executable (<prefix>/lib/wallslam/plugins),
  // which is the same in the build tree and in an install.
  void load_default_locations();
  std::vector<std::filesystem::path> default_locations() const;

  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::map<std::string, RegisteredPlugin> plugins_;
  std::vector<std::string> errors_;
  std::string loading_library_;
};

// The folder of the running executable.
std::filesystem::path executable_dir();

}  // namespace wallslam::core

// Defines the exported entry of a plugin library registering the listed
// classes. Each class has `static PluginSpec spec()` and a constructor taking
// NodeContext&.
#define WALLSLAM_PLUGIN(...)                                                          \
  extern "C" __attribute__((visibility("default"))) int wallslam_plugin_register(    \
      ::wallslam::core::Registry& registry, int abi_version) {                        \
    if (abi_version != ::wallslam::core::kPluginAbiVersion) return -1;                \
    ::wallslam::core::register_plugin_classes<__VA_ARGS__>(registry);                 \
    return 0;                                                                         \
  }

namespace wallslam::core {
template <class... Classes>
void register_plugin_classes(Registry& registry) {
  (registry.add(Classes::spec(),
                [](NodeContext& ctx) -> std::unique_ptr<Node> {
                  return std::make_unique<Classes>(ctx);
                }),
   ...);
}
}  // namespace wallslam::core
