#pragma once
// Typed plugin parameters: what a plugin declares (ParamSpec) and what a node
// receives after validation (Params).

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "wallslam/config.hpp"

namespace wallslam::core {

enum class ParamType { Bool, Int, Double, String, Path, DoubleList, StringList };
const char* to_string(ParamType type);

using ParamValue = std::variant<bool, long long, double, std::string, std::vector<double>,
                                std::vector<std::string>>;
std::string format_value(const ParamValue& value);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  ParamValue default_value;
  std::string unit;   // "m", "rad", "s", "" ...
  std::string doc;    // one line
  std::optional<double> min;
  std::optional<double> max;
  std::vector<std::string> choices;  // allowed strings, if non-empty
  std::optional<std::size_t> list_size;  // exact length for lists, if set
  // For a string with a syntax of its own (a noise model, a mount): parses
  // the value and throws InputError saying what is wrong, so a bad value is
  // refused by validation (`--check`), not when the node is built.
  std::function<void(const std::string&)> check;
};

// Converts a config value to the declared type, checking range and choices.
// `key_path` names the key in errors (e.g. "nodes[1] (slam).params.gate").
ParamValue convert_param(const ParamSpec& spec, const ConfigNode& value,
                         const std::string& key_path);

// The validated parameters of one node: every declared parameter has a value.
class Params {
 public:
  Params() = default;
  explicit Params(std::map<std::string, ParamValue> values) : values_(std::move(values)) {}

  bool get_bool(const std::string& name) const;
  long long get_int(const std::string& name) const;
  double get_double(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;
  const std::vector<double>& get_doubles(const std::string& name) const;
  const std::vector<std::string>& get_strings(const std::string& name) const;
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  const std::map<std::string, ParamValue>& all() const { return values_; }

 private:
  template <class T>
  const T& get(const std::string& name) const;
  std::map<std::string, ParamValue> values_;
};

}  // namespace wallslam::core
