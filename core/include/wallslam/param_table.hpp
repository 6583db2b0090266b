#pragma once
// Parameters declared once. Each entry binds a parameter's name, unit and
// doc string to a field of an options struct, whose default member
// initialiser is the one default. The same table declares the parameters
// in a plugin's spec (so validation, `wallslam plugins` and the README
// tables show that default) and reads a node's validated Params back into
// the struct, so the two can never disagree.
//
//   const core::ParamTable<MyOptions>& my_params() {
//     static const auto table = core::ParamTable<MyOptions>()
//         .add("gate_chi2", &MyOptions::gate_chi2, "", "Mahalanobis gate").min(0.1)
//         .choice("init", &MyOptions::init, {{"full", Init::Full}, {"paper", Init::Paper}}, "...");
//     return table;
//   }
//   spec: my_params().declare(s);    node: const MyOptions o = my_params().read(ctx.params());
//
// A field holds the value in the parameter's unit (a `_deg` field for a
// parameter in degrees), so no conversion can round a default.

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "wallslam/plugin.hpp"

namespace wallslam::core {

template <class Options>
class ParamTable {
 public:
  // A parameter of the field's type: double, int, bool, std::string or
  // std::vector<double>.
  template <class T>
  ParamTable& add(const std::string& name, T Options::*field, const std::string& unit, const std::string& doc) {
    return bind(name, [=](PluginSpec& s, const Options& d) { return s.param(name, spec_value(d.*field), unit, doc); },
                [=](const Params& p, Options& o) { o.*field = read_value<T>(p, name); });
  }
  // A string naming an input file (resolved like PluginSpec::path).
  ParamTable& path(const std::string& name, std::string Options::*field, const std::string& doc) {
    return bind(name, [=](PluginSpec& s, const Options& d) { return s.path(name, d.*field, doc); },
                [=](const Params& p, Options& o) { o.*field = p.get_string(name); });
  }
  // A string parameter restricted to the names of an enumeration's values.
  template <class Enum>
  ParamTable& choice(const std::string& name, Enum Options::*field, std::vector<std::pair<std::string, Enum>> names,
                     const std::string& doc) {
    return bind(
        name,
        [=](PluginSpec& s, const Options& d) {
          std::vector<std::string> choices;
          for (const auto& n : names) choices.push_back(n.first);
          return s.choice(name, name_of(names, d.*field, name), choices, doc);
        },
        [=](const Params& p, Options& o) {
          const std::string& chosen = p.get_string(name);
          for (const auto& n : names)
            if (n.first == chosen) o.*field = n.second;
        });
  }

  // Refine the entry just added.
  ParamTable& min(double v) { return refine([=](ParamBuilder& b) { b.min(v); }); }
  ParamTable& max(double v) { return refine([=](ParamBuilder& b) { b.max(v); }); }
  ParamTable& range(double lo, double hi) { return refine([=](ParamBuilder& b) { b.range(lo, hi); }); }
  ParamTable& size(std::size_t n) { return refine([=](ParamBuilder& b) { b.size(n); }); }
  ParamTable& check(std::function<void(const std::string&)> parse) {
    return refine([=](ParamBuilder& b) { b.check(parse); });
  }

  // Adds every parameter to `spec`, with the struct's defaults.
  void declare(PluginSpec& spec) const {
    const Options defaults{};
    for (const Entry& e : entries_) {
      ParamBuilder b = e.declare(spec, defaults);
      for (const auto& r : e.refinements) r(b);
    }
  }

  // The struct with every bound field set from validated parameters; fields
  // the table does not bind keep `base`'s values.
  Options read(const Params& params, Options base = {}) const {
    for (const Entry& e : entries_) e.read(params, base);
    return base;
  }

  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const Entry& e : entries_) n.push_back(e.name);
    return n;
  }

 private:
  struct Entry {
    std::string name;
    std::function<ParamBuilder(PluginSpec&, const Options&)> declare;
    std::function<void(const Params&, Options&)> read;
    std::vector<std::function<void(ParamBuilder&)>> refinements;
  };

  template <class Declare, class Read>
  ParamTable& bind(const std::string& name, Declare declare, Read read) {
    for (const Entry& e : entries_)
      if (e.name == name) throw std::logic_error("parameter table binds " + name + " twice");
    entries_.push_back({name, std::move(declare), std::move(read), {}});
    return *this;
  }

  ParamTable& refine(std::function<void(ParamBuilder&)> r) {
    if (entries_.empty()) throw std::logic_error("parameter table: a refinement before any parameter");
    entries_.back().refinements.push_back(std::move(r));
    return *this;
  }

  // The default as PluginSpec::param takes it (strings as C strings).
  template <class T>
  static const T& spec_value(const T& v) { return v; }
  static const char* spec_value(const std::string& v) { return v.c_str(); }

  template <class T>
  static T read_value(const Params& p, const std::string& name) {
    if constexpr (std::is_same_v<T, double>) return p.get_double(name);
    else if constexpr (std::is_same_v<T, int>) return static_cast<int>(p.get_int(name));
    else if constexpr (std::is_same_v<T, bool>) return p.get_bool(name);
    else if constexpr (std::is_same_v<T, std::string>) return p.get_string(name);
    else {
      static_assert(std::is_same_v<T, std::vector<double>>, "ParamTable: no parameter type for this field");
      return p.get_doubles(name);
    }
  }

  template <class Enum>
  static std::string name_of(const std::vector<std::pair<std::string, Enum>>& names, Enum value,
                             const std::string& param) {
    for (const auto& n : names)
      if (n.second == value) return n.first;
    throw std::logic_error("parameter " + param + ": the default has no name");
  }

  std::vector<Entry> entries_;
};

}  // namespace wallslam::core
