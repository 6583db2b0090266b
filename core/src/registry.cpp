#include "wallslam/registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "wallslam/strings.hpp"

#ifndef WALLSLAM_PLUGIN_RELDIR
#define WALLSLAM_PLUGIN_RELDIR "../lib/wallslam/plugins"
#endif

namespace wallslam::core {

namespace fs = std::filesystem;

void Registry::add(PluginSpec spec, NodeFactory factory) {
  if (plugins_.count(spec.name)) {
    std::cerr << "wallslam: warning: plugin '" << spec.name << "' from " << loading_library_
              << " ignored: already registered from " << plugins_.at(spec.name).library << "\n";
    return;
  }
  std::string name = spec.name;
  plugins_.emplace(name, RegisteredPlugin{std::move(spec), std::move(factory), loading_library_});
}

const RegisteredPlugin* Registry::find(const std::string& name) const {
  auto it = plugins_.find(name);
  if (it != plugins_.end() || !on_demand_ || all_loaded_) return it == plugins_.end() ? nullptr : &it->second;
  for (const auto& dir : default_locations()) {
    const fs::path file = dir / ("wallslam_plugin_" + name + ".so");
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) {
      load_file(file);
      break;
    }
  }
  if (!plugins_.count(name)) load_all();
  it = plugins_.find(name);
  return it == plugins_.end() ? nullptr : &it->second;
}

std::vector<const RegisteredPlugin*> Registry::plugins() const {
  if (on_demand_) load_all();
  std::vector<const RegisteredPlugin*> out;
  for (const auto& [name, p] : plugins_) out.push_back(&p);
  std::stable_sort(out.begin(), out.end(), [](const auto* a, const auto* b) {
    if (a->spec.kind != b->spec.kind) return a->spec.kind < b->spec.kind;
    return a->spec.name < b->spec.name;
  });
  return out;
}

std::vector<std::string> Registry::names() const {
  if (on_demand_) load_all();
  std::vector<std::string> out;
  for (const auto& [name, p] : plugins_) out.push_back(name);
  return out;
}

int Registry::load_directory(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("wallslam_plugin_", 0) == 0 && entry.path().extension() == ".so")
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  int loaded = 0;
  for (const auto& file : files) loaded += load_file(file) ? 1 : 0;
  return loaded;
}

bool Registry::load_file(const fs::path& file) const {
  if (!loaded_files_.insert(file.lexically_normal()).second) return true;  // loaded before
  // Libraries stay loaded for the life of the process: nodes, specs and
  // factories all live in them.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    errors_.push_back(file.string() + ": " + dlerror());
    return false;
  }
  using RegisterFn = int (*)(Registry&, int);
  auto fn = reinterpret_cast<RegisterFn>(dlsym(handle, "wallslam_plugin_register"));
  if (!fn) {
    errors_.push_back(file.string() + ": no wallslam_plugin_register entry");
    return false;
  }
  loading_library_ = file.string();
  // Registering adds plugins: the one state a lookup may change.
  const int rc = fn(const_cast<Registry&>(*this), kPluginAbiVersion);
  loading_library_.clear();
  if (rc != 0) {
    errors_.push_back(file.string() + ": built for another plugin API version (this is " +
                      std::to_string(kPluginAbiVersion) + ")");
    return false;
  }
  return true;
}

void Registry::load_all() const {
  if (all_loaded_) return;
  all_loaded_ = true;
  for (const auto& dir : default_locations()) const_cast<Registry&>(*this).load_directory(dir);
}

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

std::vector<fs::path> Registry::default_locations() const {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("WALLSLAM_PLUGIN_PATH")) {
    for (const auto& part : split(env, ':'))
      if (!part.empty()) dirs.emplace_back(part);
  }
  const fs::path build_tree = (executable_dir() / ".." / "lib" / "wallslam" / "plugins");
  const fs::path install_tree = (executable_dir() / WALLSLAM_PLUGIN_RELDIR);
  dirs.push_back(build_tree.lexically_normal());
  if (install_tree.lexically_normal() != build_tree.lexically_normal())
    dirs.push_back(install_tree.lexically_normal());
  return dirs;
}

void Registry::load_default_locations() {
  on_demand_ = false;
  load_all();
}

void Registry::load_on_demand() { on_demand_ = true; }

}  // namespace wallslam::core
