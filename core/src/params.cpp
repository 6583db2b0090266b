#include "wallslam/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "wallslam/strings.hpp"

namespace wallslam::core {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::Path: return "path";
    case ParamType::DoubleList: return "list<double>";
    case ParamType::StringList: return "list<string>";
  }
  return "?";
}

static std::string format_double(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

std::string format_value(const ParamValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_double(d); }
    std::string operator()(const std::string& s) const { return s.empty() ? "\"\"" : s; }
    std::string operator()(const std::vector<double>& v) const {
      std::vector<std::string> parts;
      for (double d : v) parts.push_back(format_double(d));
      return "[" + join(parts, ", ") + "]";
    }
    std::string operator()(const std::vector<std::string>& v) const {
      return "[" + join(v, ", ") + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

static void check_range(const ParamSpec& spec, double v, const ConfigNode& node,
                        const std::string& key_path) {
  if (!std::isfinite(v))
    throw InputError(node.location(), key_path + ": " + format_double(v) + " is not a finite number");
  if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max)) {
    std::string bounds;
    if (spec.min && spec.max)
      bounds = "between " + format_double(*spec.min) + " and " + format_double(*spec.max);
    else if (spec.min)
      bounds = ">= " + format_double(*spec.min);
    else
      bounds = "<= " + format_double(*spec.max);
    throw InputError(node.location(),
                     key_path + ": " + format_double(v) + " is out of range, expected " + bounds);
  }
}

// The parser's own words, placed at the key that gave the value.
static void check_syntax(const ParamSpec& spec, const std::string& v, const ConfigNode& node,
                         const std::string& key_path) {
  try {
    spec.check(v);
  } catch (const InputError& e) {
    throw InputError(node.location(), key_path + ": " + e.problem());
  }
}

ParamValue convert_param(const ParamSpec& spec, const ConfigNode& node,
                         const std::string& key_path) {
  switch (spec.type) {
    case ParamType::Bool: return node.as_bool(key_path);
    case ParamType::Int: {
      const long long v = node.as_int(key_path);
      check_range(spec, static_cast<double>(v), node, key_path);
      return v;
    }
    case ParamType::Double: {
      const double v = node.as_double(key_path);
      check_range(spec, v, node, key_path);
      return v;
    }
    case ParamType::String:
    case ParamType::Path: {
      std::string v = node.as_string(key_path);
      if (!spec.choices.empty()) {
        bool ok = false;
        for (const auto& c : spec.choices) ok = ok || c == v;
        if (!ok)
          throw InputError(node.location(), key_path + ": '" + v + "' is not one of " +
                                                join(spec.choices, ", ") +
                                                did_you_mean(v, spec.choices));
      }
      if (spec.check) check_syntax(spec, v, node, key_path);
      return v;
    }
    case ParamType::DoubleList: {
      std::vector<double> v = node.as_double_list(key_path);
      if (spec.list_size && v.size() != *spec.list_size)
        throw InputError(node.location(), key_path + ": expected " +
                                              std::to_string(*spec.list_size) + " numbers, got " +
                                              std::to_string(v.size()));
      for (double d : v) check_range(spec, d, node, key_path);
      return v;
    }
    case ParamType::StringList: {
      if (!node.is_sequence())
        throw InputError(node.location(), key_path + ": expected a list of names");
      std::vector<std::string> v;
      for (const auto& item : node.items()) v.push_back(item.as_string(key_path));
      return v;
    }
  }
  throw std::logic_error("unhandled parameter type");
}

template <class T>
const T& Params::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' was not declared");
  const T* v = std::get_if<T>(&it->second);
  if (!v) throw std::logic_error("parameter '" + name + "' read with the wrong type");
  return *v;
}

bool Params::get_bool(const std::string& name) const { return get<bool>(name); }
long long Params::get_int(const std::string& name) const { return get<long long>(name); }
double Params::get_double(const std::string& name) const {
  auto it = values_.find(name);
  if (it != values_.end())
    if (const long long* i = std::get_if<long long>(&it->second)) return static_cast<double>(*i);
  return get<double>(name);
}
const std::string& Params::get_string(const std::string& name) const {
  return get<std::string>(name);
}
const std::vector<double>& Params::get_doubles(const std::string& name) const {
  return get<std::vector<double>>(name);
}
const std::vector<std::string>& Params::get_strings(const std::string& name) const {
  return get<std::vector<std::string>>(name);
}

}  // namespace wallslam::core
