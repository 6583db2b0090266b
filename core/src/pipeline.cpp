#include "wallslam/pipeline.hpp"

#include <cctype>
#include <map>
#include <set>

#include "wallslam/bus.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::core {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kTopLevelKeys = {"description", "transport", "output_dir",
                                                "seed",        "robot",     "nodes"};
const std::vector<std::string> kNodeKeys = {"name", "plugin", "params", "publishes", "subscribes", "thread"};

bool is_word(const std::string& s, bool allow_dash) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || (allow_dash && c == '-')))
      return false;
  return true;
}

SourceLocation command_line(const std::string& what) {
  SourceLocation loc;
  loc.file = "command line";
  loc.where = what;
  return loc;
}

// Sets `value` at the dotted `path` below `node`, creating maps as needed.
void set_path(ConfigNode& node, const std::vector<std::string>& path, std::size_t i,
              const ConfigNode& value, const SourceLocation& where) {
  if (i + 1 == path.size()) {
    node.set(path[i], value, where);
    return;
  }
  ConfigNode* child = node.find(path[i]);
  if (!child || !child->is_map()) {
    node.set(path[i], ConfigNode::map(where), where);
    child = node.find(path[i]);
  }
  set_path(*child, path, i + 1, value, where);
}

ConfigNode* find_node_entry(ConfigNode& root, const std::string& name) {
  ConfigNode* nodes = root.find("nodes");
  if (!nodes || !nodes->is_sequence()) return nullptr;
  for (auto& n : nodes->items()) {
    if (!n.is_map()) continue;
    const ConfigNode* nm = n.find("name");
    if (nm && nm->is_scalar() && nm->text() == name) return &n;
  }
  return nullptr;
}

std::vector<std::string> node_names(const ConfigNode& root) {
  std::vector<std::string> names;
  const ConfigNode* nodes = root.find("nodes");
  if (!nodes || !nodes->is_sequence()) return names;
  for (const auto& n : nodes->items())
    if (n.is_map())
      if (const ConfigNode* nm = n.find("name"); nm && nm->is_scalar()) names.push_back(nm->text());
  return names;
}

void apply_override(ConfigNode& root, const Override& o,
                    std::map<std::string, std::string>& plugin_in_file) {
  const SourceLocation where = command_line("--set " + o.key + "=" + o.value);
  const ConfigNode value = parse_inline_value(o.value, where);
  std::vector<std::string> path = split(o.key, '.');
  for (const auto& part : path)
    if (part.empty()) throw InputError(where, "bad key '" + o.key + "'");
  if (path.size() == 1) {
    if (path[0] == "nodes" || path[0] == "robot")
      throw InputError(where, "'" + path[0] + "' cannot be replaced from the command line; set one of its keys");
    bool known = false;
    for (const auto& k : kTopLevelKeys) known = known || k == path[0];
    if (!known)
      throw InputError(where, "unknown top-level key '" + path[0] + "'" +
                                  did_you_mean(path[0], kTopLevelKeys));
    root.set(path[0], value, where);
    return;
  }
  ConfigNode* node = find_node_entry(root, path[0]);
  if (!node && path[0] == "robot") {
    ConfigNode* robot = root.find("robot");
    if (!robot || !robot->is_map()) {
      root.set("robot", ConfigNode::map(where), where);
      robot = root.find("robot");
    }
    set_path(*robot, path, 1, value, where);
    return;
  }
  if (!node)
    throw InputError(where, "no node named '" + path[0] + "'" + did_you_mean(path[0], node_names(root)));
  const std::string& field = path[1];
  if (field == "plugin" || field == "name") {
    if (path.size() != 2 || !value.is_scalar())
      throw InputError(where, "'" + o.key + "' takes a single name");
    if (field == "name") throw InputError(where, "node names cannot be changed with --set");
    if (const ConfigNode* old = node->find("plugin"); old && old->is_scalar())
      plugin_in_file.emplace(path[0], old->text());
    node->set("plugin", value, where);
    return;
  }
  if (field == "thread") {
    if (path.size() != 2 || !value.is_scalar()) throw InputError(where, "'" + o.key + "' takes true or false");
    node->set("thread", value, where);
    return;
  }
  if (field == "publishes" || field == "subscribes" || field == "params") {
    if (path.size() < 3) throw InputError(where, "'" + o.key + "' needs a key after '" + field + "'");
    ConfigNode* section = node->find(field);
    if (!section || !section->is_map()) {
      node->set(field, ConfigNode::map(where), where);
      section = node->find(field);
    }
    set_path(*section, path, 2, value, where);
    return;
  }
  // node.key is shorthand for node.params.key
  ConfigNode* params = node->find("params");
  if (!params || !params->is_map()) {
    node->set("params", ConfigNode::map(where), where);
    params = node->find("params");
  }
  set_path(*params, path, 1, value, where);
}

std::string scalar_field(const ConfigNode& map, const std::string& key, const std::string& path,
                         bool required) {
  const ConfigNode* v = map.find(key);
  if (!v) {
    if (required) throw InputError(map.location(), path + ": missing '" + key + "'");
    return "";
  }
  if (!v->is_scalar()) throw InputError(v->location(), path + "." + key + ": expected a single value");
  return v->text();
}

NodeConfig parse_node(const ConfigNode& n, std::size_t index, std::set<std::string>& seen) {
  std::string path = "nodes[" + std::to_string(index) + "]";
  if (!n.is_map()) throw InputError(n.location(), path + ": expected a map with name and plugin");
  NodeConfig node;
  node.location = n.location();
  node.name = scalar_field(n, "name", path, true);
  path += " (" + node.name + ")";
  node.key_path = path;
  n.require_only(kNodeKeys, path);
  if (!is_word(node.name, true))
    throw InputError(n.at("name").location(), path + ".name: use letters, digits, '_' and '-'");
  if (!seen.insert(node.name).second)
    throw InputError(n.at("name").location(), path + ".name: a node named '" + node.name + "' already exists");
  node.plugin = scalar_field(n, "plugin", path, true);
  node.plugin_location = n.at("plugin").location();
  node.plugin_in_file = node.plugin;
  if (const ConfigNode* t = n.find("thread")) {
    node.own_thread = t->as_bool(path + ".thread");
    node.thread_location = t->location();
  }
  for (const char* section : {"params", "publishes", "subscribes"}) {
    const ConfigNode* s = n.find(section);
    ConfigNode value = s ? *s : ConfigNode::map(n.location());
    if (value.is_null()) value = ConfigNode::map(value.location());
    if (!value.is_map())
      throw InputError(value.location(), path + "." + section + ": expected a map");
    if (std::string(section) != "params") {
      for (const auto& [port, channel] : value.entries()) {
        if (!channel.is_scalar() || !is_word(channel.text(), false))
          throw InputError(channel.location(), path + "." + section + "." + port +
                                                   ": expected a channel name (letters, digits, '_')");
      }
    }
    if (std::string(section) == "params") node.params = value;
    else if (std::string(section) == "publishes") node.publishes = value;
    else node.subscribes = value;
  }
  return node;
}

}  // namespace

Override Override::parse(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(command_line("--set " + text), "expected --set key=value, e.g. --set slam.plugin=ekf");
  return Override{trim(text.substr(0, eq)), text.substr(eq + 1)};
}

PipelineErrors::PipelineErrors(std::vector<InputError> errors)
    : std::runtime_error([&] {
        std::vector<std::string> lines;
        for (const auto& e : errors) lines.emplace_back(e.what());
        return join(lines, "\n");
      }()),
      errors_(std::move(errors)) {}

PipelineConfig load_pipeline(const fs::path& file, const Variables& vars,
                             const std::vector<Override>& overrides) {
  PipelineConfig cfg;
  cfg.file = file;
  cfg.root = load_config_file(file, vars);
  if (!cfg.root.is_map())
    throw InputError(SourceLocation{file.string()}, "a pipeline is a map with 'nodes:'");
  std::map<std::string, std::string> plugin_in_file;
  for (const auto& o : overrides) apply_override(cfg.root, o, plugin_in_file);

  const ConfigNode& root = cfg.root;
  root.require_only(kTopLevelKeys, "pipeline");
  if (const ConfigNode* t = root.find("transport")) {
    cfg.transport = t->as_string("transport");
    if (!is_supported_transport(cfg.transport))
      throw InputError(t->location(), "transport '" + cfg.transport +
                                          "': expected memq://, udpm://GROUP:PORT... or tcpq://HOST:PORT");
  }
  if (const ConfigNode* o = root.find("output_dir")) cfg.output_dir = o->as_string("output_dir");
  if (const ConfigNode* s = root.find("seed")) {
    const long long seed = s->as_int("seed");
    if (seed < 0) throw InputError(s->location(), "seed: expected a non-negative integer");
    cfg.seed = static_cast<uint64_t>(seed);
  }
  if (const ConfigNode* r = root.find("robot")) cfg.robot = *r;
  const ConfigNode* nodes = root.find("nodes");
  if (!nodes || !nodes->is_sequence() || nodes->items().empty())
    throw InputError(nodes ? nodes->location() : root.location(),
                     "nodes: expected a list of nodes (name, plugin, params, publishes, subscribes)");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < nodes->items().size(); ++i) {
    NodeConfig node = parse_node(nodes->items()[i], i, seen);
    if (auto it = plugin_in_file.find(node.name); it != plugin_in_file.end())
      node.plugin_in_file = it->second;
    cfg.nodes.push_back(std::move(node));
  }
  return cfg;
}

const NodePlan* PipelinePlan::find(const std::string& node) const {
  for (const auto& n : nodes)
    if (n.name == node) return &n;
  return nullptr;
}

namespace {

struct ChannelUse {
  std::string node;
  std::string node_port;  // "slam.motion"
  std::string type_name;
  int64_t type_hash;
  SourceLocation where;
  bool publishes;
};

std::string resolve_input_path(const std::string& value, const SourceLocation& where,
                               const std::string& key_path) {
  if (value.empty()) return value;
  const fs::path p(value);
  std::error_code ec;
  if (p.is_absolute() || fs::exists(p, ec)) {
    if (!fs::exists(p, ec)) throw InputError(where, key_path + ": no such file '" + value + "'");
    return value;
  }
  if (where.line > 0) {  // written in a file: also try next to that file
    const fs::path beside = fs::path(where.file).parent_path() / p;
    if (fs::exists(beside, ec)) return beside.lexically_normal().string();
    throw InputError(where, key_path + ": no such file '" + value +
                                "' (looked in the working directory and in " +
                                fs::path(where.file).parent_path().string() + ")");
  }
  throw InputError(where, key_path + ": no such file '" + value + "'");
}

Params validate_params(const NodeConfig& node, const PluginSpec& spec, const Registry& registry,
                       std::vector<InputError>& errors, std::vector<std::string>& notes) {
  std::map<std::string, ParamValue> values;
  for (const auto& p : spec.params) values[p.name] = p.default_value;
  const RegisteredPlugin* original =
      node.plugin_in_file != node.plugin ? registry.find(node.plugin_in_file) : nullptr;
  for (const auto& [key, value] : node.params.entries()) {
    const std::string key_path = node.key_path + ".params." + key;
    const ParamSpec* p = spec.find_param(key);
    if (!p) {
      if (original && original->spec.find_param(key)) {
        notes.push_back("node '" + node.name + "': parameter '" + key + "' of " +
                        node.plugin_in_file + " dropped, " + node.plugin + " has no such parameter");
        continue;
      }
      errors.emplace_back(node.params.key_location(key),
                          key_path + ": unknown parameter of plugin '" + spec.name + "'" +
                              did_you_mean(key, spec.param_names()));
      continue;
    }
    try {
      ParamValue v = convert_param(*p, value, key_path);
      if (p->type == ParamType::Path)
        v = resolve_input_path(std::get<std::string>(v), value.location(), key_path);
      values[key] = std::move(v);
    } catch (const InputError& e) {
      errors.push_back(e);
    }
  }
  return Params(std::move(values));
}

void check_ports(const NodeConfig& node, const PluginSpec& spec, bool publishing,
                 std::map<std::string, std::vector<ChannelUse>>& channels,
                 std::map<std::string, std::string>& wiring, std::vector<InputError>& errors) {
  const ConfigNode& section = publishing ? node.publishes : node.subscribes;
  const char* name = publishing ? "publishes" : "subscribes";
  const auto& ports = publishing ? spec.publishes : spec.subscribes;
  std::vector<std::string> port_names;
  for (const auto& p : ports) port_names.push_back(p.name);
  for (const auto& [port, channel] : section.entries()) {
    const PortSpec* p = publishing ? spec.find_publish(port) : spec.find_subscribe(port);
    if (!p) {
      errors.emplace_back(section.key_location(port),
                          node.key_path + "." + name + "." + port + ": plugin '" + spec.name +
                              "' has no " + (publishing ? "output" : "input") + " port '" + port +
                              "'" + did_you_mean(port, port_names));
      continue;
    }
    wiring[port] = channel.text();
    channels[channel.text()].push_back(
        {node.name, node.name + "." + port, p->type_name, p->type_hash, channel.location(), publishing});
  }
  if (!publishing) {
    for (const auto& p : ports)
      if (p.required && !section.find(p.name))
        errors.emplace_back(node.location, node.key_path + ".subscribes: required input '" + p.name +
                                               "' (" + p.type_name + ") is not wired");
  }
}

// `complete`: every node's plugin is known, so every publisher is known.
void check_channels(const std::map<std::string, std::vector<ChannelUse>>& channels, bool complete,
                    std::vector<InputError>& errors) {
  for (const auto& [channel, uses] : channels) {
    const ChannelUse* first_pub = nullptr;
    for (const auto& u : uses)
      if (u.publishes && !first_pub) first_pub = &u;
    if (!first_pub) {
      if (!complete) continue;  // an unknown plugin may publish it
      for (const auto& u : uses)
        errors.emplace_back(u.where, "subscribes " + u.node_port + ": channel '" + channel +
                                         "' is not published by any node");
      continue;
    }
    for (const auto& u : uses) {
      if (u.type_hash != first_pub->type_hash)
        errors.emplace_back(u.where, "channel '" + channel + "' would carry two message types: " +
                                         first_pub->type_name + " from " + first_pub->node_port +
                                         " and " + u.type_name + " at " + u.node_port);
    }
  }
}

// A node that reads a channel it writes would answer its own messages for
// ever. (Longer loops are how the SLAM nodes talk back to the wall extractor,
// once a scan; a loop that runs away is stopped by the bus at run time.)
void check_self_loops(const std::map<std::string, std::vector<ChannelUse>>& channels,
                      std::vector<InputError>& errors) {
  for (const auto& [channel, uses] : channels)
    for (const auto& in : uses)
      if (!in.publishes)
        for (const auto& out : uses)
          if (out.publishes && out.node == in.node)
            errors.emplace_back(in.where, "subscribes " + in.node_port + ": channel '" + channel +
                                              "' is written by the same node (" + out.node_port +
                                              "); a node cannot read its own output");
}

}  // namespace

PipelinePlan validate_pipeline(const PipelineConfig& config, const Registry& registry) {
  PipelinePlan plan;
  plan.config = config;
  std::vector<InputError> errors;
  try {
    plan.robot = RobotModel::from_config(config.robot);
  } catch (const InputError& e) {
    errors.push_back(e);
  }
  std::map<std::string, std::vector<ChannelUse>> channels;
  bool all_known = true;
  for (const auto& node : config.nodes) {
    const RegisteredPlugin* plugin = registry.find(node.plugin);
    if (!plugin) {
      all_known = false;
      errors.emplace_back(node.plugin_location, node.key_path + ".plugin: unknown plugin '" + node.plugin +
                                             "'" + did_you_mean(node.plugin, registry.names()) +
                                             "; `wallslam plugins` lists them");
      continue;
    }
    NodePlan np;
    np.name = node.name;
    np.plugin = plugin;
    np.params = validate_params(node, plugin->spec, registry, errors, plan.notes);
    check_ports(node, plugin->spec, true, channels, np.wiring.publishes, errors);
    check_ports(node, plugin->spec, false, channels, np.wiring.subscribes, errors);
    np.own_thread = node.own_thread;
    // A node on its own thread must not send: what it sent would reach
    // the others at a moment of the thread's choosing.
    if (node.own_thread && (plugin->spec.kind == PluginKind::Source || !np.wiring.publishes.empty()))
      errors.emplace_back(node.thread_location,
                          node.key_path + ".thread: a thread of its own is for nodes that publish nothing (sinks); " +
                              (np.wiring.publishes.empty() ? std::string("this is a source")
                                                           : "this one publishes '" + np.wiring.publishes.begin()->first + "'"));
    plan.nodes.push_back(std::move(np));
  }
  check_channels(channels, all_known, errors);
  check_self_loops(channels, errors);
  if (!errors.empty()) throw PipelineErrors(std::move(errors));
  return plan;
}

}  // namespace wallslam::core
