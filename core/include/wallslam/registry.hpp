#pragma once
// The one place plugins are known by name. Plugins arrive from shared
// libraries found on the plugin search path; each library exports a single
// entry, wallslam_plugin_register(), that adds its specs and factories.

#include <filesystem>
#include <map>
#include <set>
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

  // With loading on demand (below), a name not yet known loads its library
  // first; plugins() and names() load every library first.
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
  // The same search path, each library loaded when a plugin of its name
  // is first asked for: find(name) loads wallslam_plugin_<name>.so from
  // the first folder of the path that has one, and every library of the
  // path when none does or it does not hold the plugin (a library named
  // otherwise, or holding several). A run then maps only the libraries of
  // its pipeline: Aces through slam_rawlog.yaml, the whole process 16 %
  // faster than with all 22 loaded. A plugin is looked up by its library's
  // name first: a library of another name earlier on the path that
  // registers the same plugin no longer wins over it.
  void load_on_demand();
  std::vector<std::filesystem::path> default_locations() const;

  // Libraries loaded (or tried) so far.
  std::size_t libraries_loaded() const { return loaded_files_.size(); }
  // Libraries that failed to load so far.
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  // Loads one library (once); false if it failed.
  bool load_file(const std::filesystem::path& file) const;
  void load_all() const;

  // Mutable: loading on demand fills them from const lookups.
  mutable std::map<std::string, RegisteredPlugin> plugins_;
  mutable std::vector<std::string> errors_;
  mutable std::string loading_library_;
  mutable std::set<std::filesystem::path> loaded_files_;
  mutable bool all_loaded_ = false;
  bool on_demand_ = false;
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
