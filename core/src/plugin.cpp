#include "wallslam/plugin.hpp"

#include <stdexcept>

namespace wallslam::core {

const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::Source: return "source";
    case PluginKind::Feature: return "feature";
    case PluginKind::Filter: return "filter";
    case PluginKind::Explore: return "explore";
    case PluginKind::Sink: return "sink";
  }
  return "?";
}

static ParamBuilder add_param(PluginSpec& spec, const std::string& name, ParamType type,
                              ParamValue value, const std::string& unit, const std::string& doc) {
  if (spec.find_param(name))
    throw std::logic_error("plugin " + spec.name + " declares parameter " + name + " twice");
  ParamSpec p;
  p.name = name;
  p.type = type;
  p.default_value = std::move(value);
  p.unit = unit;
  p.doc = doc;
  spec.params.push_back(std::move(p));
  return ParamBuilder(spec.params.back());
}

ParamBuilder PluginSpec::param(const std::string& n, double v, const std::string& unit,
                               const std::string& doc) {
  return add_param(*this, n, ParamType::Double, v, unit, doc);
}
ParamBuilder PluginSpec::param(const std::string& n, int v, const std::string& unit,
                               const std::string& doc) {
  return add_param(*this, n, ParamType::Int, static_cast<long long>(v), unit, doc);
}
ParamBuilder PluginSpec::param(const std::string& n, bool v, const std::string& unit,
                               const std::string& doc) {
  return add_param(*this, n, ParamType::Bool, v, unit, doc);
}
ParamBuilder PluginSpec::param(const std::string& n, const char* v, const std::string& unit,
                               const std::string& doc) {
  return add_param(*this, n, ParamType::String, std::string(v), unit, doc);
}
ParamBuilder PluginSpec::param(const std::string& n, std::vector<double> v,
                               const std::string& unit, const std::string& doc) {
  return add_param(*this, n, ParamType::DoubleList, std::move(v), unit, doc);
}
ParamBuilder PluginSpec::param(const std::string& n, std::vector<std::string> v,
                               const std::string& unit, const std::string& doc) {
  return add_param(*this, n, ParamType::StringList, std::move(v), unit, doc);
}

ParamBuilder PluginSpec::path(const std::string& n, const std::string& v, const std::string& doc) {
  return add_param(*this, n, ParamType::Path, v, "", doc);
}

ParamBuilder PluginSpec::choice(const std::string& n, const std::string& v,
                                std::vector<std::string> choices, const std::string& doc) {
  ParamBuilder b = add_param(*this, n, ParamType::String, v, "", doc);
  params.back().choices = std::move(choices);
  return b;
}

const ParamSpec* PluginSpec::find_param(const std::string& n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

std::vector<std::string> PluginSpec::param_names() const {
  std::vector<std::string> names;
  for (const auto& p : params) names.push_back(p.name);
  return names;
}

const PortSpec* PluginSpec::find_publish(const std::string& port) const {
  for (const auto& p : publishes)
    if (p.name == port) return &p;
  return nullptr;
}

const PortSpec* PluginSpec::find_subscribe(const std::string& port) const {
  for (const auto& p : subscribes)
    if (p.name == port) return &p;
  return nullptr;
}

NodeContext::NodeContext(std::string name, const PluginSpec& spec, Params params, Wiring wiring,
                         Bus& bus, const RobotModel& robot, uint64_t seed,
                         std::filesystem::path output_dir, NodeMetrics& metrics)
    : name_(std::move(name)),
      spec_(spec),
      params_(std::move(params)),
      wiring_(std::move(wiring)),
      bus_(bus),
      robot_(robot),
      seed_(seed),
      output_dir_(std::move(output_dir)),
      metrics_(metrics) {}

bool NodeContext::publishes(const std::string& port) const {
  return wiring_.publishes.count(port) > 0;
}

bool NodeContext::subscribes(const std::string& port) const {
  return wiring_.subscribes.count(port) > 0;
}

void NodeContext::check_port(const std::string& port, int64_t hash, bool publish) const {
  const PortSpec* p = publish ? spec_.find_publish(port) : spec_.find_subscribe(port);
  if (!p)
    throw std::logic_error("plugin " + spec_.name + " uses undeclared port '" + port + "'");
  if (p->type_hash != hash)
    throw std::logic_error("plugin " + spec_.name + " uses port '" + port +
                           "' with another message type than it declared");
}

}  // namespace wallslam::core
