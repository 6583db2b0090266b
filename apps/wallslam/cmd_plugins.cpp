// wallslam plugins: what is installed, with parameters and ports.

#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "pipeline_options.hpp"
#include "wallslam/io/json_text.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::app {

namespace {

struct PluginsArgs {
  std::string name;
  bool json = false;
  bool paths = false;
};

// "[0, 1]", "[>= 0]", "" (no bound): the valid values of a number.
std::string range_text(const core::ParamSpec& prm) {
  if (!prm.min && !prm.max) return "";
  if (prm.min && prm.max) return "[" + core::format_value(*prm.min) + ", " + core::format_value(*prm.max) + "]";
  return prm.min ? "[>= " + core::format_value(*prm.min) + "]" : "[<= " + core::format_value(*prm.max) + "]";
}

void print_text(const core::RegisteredPlugin& p) {
  const auto& s = p.spec;
  std::cout << s.name << "  [" << core::to_string(s.kind) << "]  " << s.summary << "\n";
  for (const auto& prm : s.params) {
    std::string type = core::to_string(prm.type);
    if (!prm.choices.empty()) type = core::join(prm.choices, "|");
    std::cout << "    " << std::left << std::setw(28) << prm.name << " " << std::setw(14) << type
              << " = " << std::setw(12) << core::format_value(prm.default_value)
              << (prm.unit.empty() ? "" : " [" + prm.unit + "]") << "  " << prm.doc
              << (range_text(prm).empty() ? "" : " " + range_text(prm)) << "\n";
  }
  for (const auto& port : s.subscribes)
    std::cout << "    in   " << std::setw(22) << port.name << " " << std::setw(24) << port.type_name
              << (port.required ? "" : " (optional)") << "  " << port.doc << "\n";
  for (const auto& port : s.publishes)
    std::cout << "    out  " << std::setw(22) << port.name << " " << std::setw(24) << port.type_name
              << "  " << port.doc << "\n";
}

nlohmann::ordered_json to_json(const core::RegisteredPlugin& p) {
  nlohmann::ordered_json j;
  j["name"] = p.spec.name;
  j["kind"] = core::to_string(p.spec.kind);
  j["summary"] = p.spec.summary;
  j["library"] = p.library;
  for (const auto& prm : p.spec.params) {
    nlohmann::ordered_json q;
    q["name"] = prm.name;
    q["type"] = core::to_string(prm.type);
    q["default"] = core::format_value(prm.default_value);
    q["unit"] = prm.unit;
    q["doc"] = prm.doc;
    if (!prm.choices.empty()) q["choices"] = prm.choices;
    if (prm.min) q["min"] = *prm.min;
    if (prm.max) q["max"] = *prm.max;
    j["params"].push_back(q);
  }
  for (const auto* list : {&p.spec.subscribes, &p.spec.publishes}) {
    const char* key = list == &p.spec.subscribes ? "subscribes" : "publishes";
    j[key] = nlohmann::ordered_json::array();
    for (const auto& port : *list)
      j[key].push_back({{"port", port.name}, {"type", port.type_name}, {"required", port.required},
                        {"doc", port.doc}});
  }
  return j;
}

int run(const PluginsArgs& a) {
  const core::Registry registry = load_registry();
  if (!a.paths) registry.plugins();  // every library, and its warnings, before the list
  warn_plugin_errors(registry);
  if (a.paths) {
    for (const auto& d : registry.default_locations()) std::cout << d.string() << "\n";
    return kExitOk;
  }
  std::vector<const core::RegisteredPlugin*> list;
  if (a.name.empty()) {
    list = registry.plugins();
  } else if (const auto* p = registry.find(a.name)) {
    list.push_back(p);
  } else {
    print_error("no plugin named '" + a.name + "'" + core::did_you_mean(a.name, registry.names()));
    return kExitFailure;
  }
  if (a.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto* p : list) j.push_back(to_json(*p));
    std::cout << core::io::json_text(j) << "\n";
    return kExitOk;
  }
  for (const auto* p : list) {
    print_text(*p);
    std::cout << "\n";
  }
  std::cout << list.size() << " plugin(s)\n";
  return kExitOk;
}

}  // namespace

CommandFn add_plugins_command(CLI::App& app) {
  auto args = std::make_shared<PluginsArgs>();
  CLI::App* cmd = app.add_subcommand("plugins", "List the plugins: kind, summary, parameters, ports");
  cmd->add_option("name", args->name, "Show only this plugin");
  cmd->add_flag("--json", args->json, "Print as JSON");
  cmd->add_flag("--paths", args->paths, "Print the plugin search path and exit");
  return [args] { return run(*args); };
}

}  // namespace wallslam::app
