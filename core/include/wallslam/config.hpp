#pragma once
// A YAML configuration tree that remembers, for every node, the file and line
// it came from (also across $include), so that any error about a key can name
// its place. Loading substitutes ${VAR} / ${VAR|default} in the text and
// replaces `$include{relative/file.yaml}` scalars by the included tree.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "wallslam/error.hpp"

namespace wallslam::core {

class ConfigNode {
 public:
  enum class Kind { Null, Scalar, Sequence, Map };

  ConfigNode() = default;
  static ConfigNode scalar(std::string value, SourceLocation where);
  static ConfigNode map(SourceLocation where);
  static ConfigNode sequence(SourceLocation where);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_scalar() const { return kind_ == Kind::Scalar; }
  bool is_map() const { return kind_ == Kind::Map; }
  bool is_sequence() const { return kind_ == Kind::Sequence; }
  const SourceLocation& location() const { return location_; }
  void set_location(SourceLocation where) { location_ = std::move(where); }
  // True for scalars written in quotes: they are strings whatever they look like.
  bool quoted() const { return quoted_; }
  void set_quoted(bool q) { quoted_ = q; }

  // Scalars.
  const std::string& text() const;  // throws InputError if not a scalar
  double as_double(const std::string& key_path) const;
  long long as_int(const std::string& key_path) const;
  bool as_bool(const std::string& key_path) const;
  std::string as_string(const std::string& key_path) const;
  std::vector<double> as_double_list(const std::string& key_path) const;

  // Maps (keys kept in file order).
  const std::vector<std::pair<std::string, ConfigNode>>& entries() const { return map_; }
  const ConfigNode* find(const std::string& key) const;
  ConfigNode* find(const std::string& key);
  const ConfigNode& at(const std::string& key) const;  // throws InputError naming the key
  // Replaces or appends; `key_location` is where the key was written.
  void set(const std::string& key, ConfigNode value,
           std::optional<SourceLocation> key_location = std::nullopt);
  bool erase(const std::string& key);
  std::vector<std::string> keys() const;
  // Location of the key itself (for "unknown key" errors).
  SourceLocation key_location(const std::string& key) const;

  // Sequences.
  const std::vector<ConfigNode>& items() const { return seq_; }
  std::vector<ConfigNode>& items() { return seq_; }
  void push_back(ConfigNode item) { seq_.push_back(std::move(item)); }

  // Fails with InputError naming the first key not in `allowed`.
  void require_only(const std::vector<std::string>& allowed, const std::string& what) const;

  // Back to YAML text (for echoing a resolved pipeline).
  std::string to_yaml() const;

 private:
  Kind kind_ = Kind::Null;
  std::string scalar_;
  bool quoted_ = false;
  std::vector<std::pair<std::string, ConfigNode>> map_;
  std::vector<SourceLocation> key_locations_;
  std::vector<ConfigNode> seq_;
  SourceLocation location_;
};

// Variables for ${VAR} substitution: explicit ones first, then the environment.
class Variables {
 public:
  void set(const std::string& name, const std::string& value) { values_[name] = value; }
  std::optional<std::string> get(const std::string& name) const;

 private:
  std::map<std::string, std::string> values_;
};

// Replaces ${VAR} and ${VAR|default} (defaults may nest) in one line of text,
// leaving YAML comments alone. Throws InputError for an unset variable without
// default or an unterminated reference.
std::string substitute_variables(const std::string& line, const Variables& vars,
                                 const SourceLocation& where);

// Parses a YAML file: substitution, then parsing, then $include expansion.
ConfigNode load_config_file(const std::filesystem::path& file, const Variables& vars);
// Same for text held in memory; `name` is used in error messages and as the
// base for relative $include paths.
ConfigNode load_config_text(const std::string& text, const std::filesystem::path& name,
                            const Variables& vars);

// Parses a single YAML scalar or flow value given on the command line.
ConfigNode parse_inline_value(const std::string& text, const SourceLocation& where);

}  // namespace wallslam::core
