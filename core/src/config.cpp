#include "wallslam/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "wallslam/strings.hpp"

namespace wallslam::core {

namespace fs = std::filesystem;

// ---------------------------------------------------------------- ConfigNode

ConfigNode ConfigNode::scalar(std::string value, SourceLocation where) {
  ConfigNode n;
  n.kind_ = Kind::Scalar;
  n.scalar_ = std::move(value);
  n.location_ = std::move(where);
  return n;
}

ConfigNode ConfigNode::map(SourceLocation where) {
  ConfigNode n;
  n.kind_ = Kind::Map;
  n.location_ = std::move(where);
  return n;
}

ConfigNode ConfigNode::sequence(SourceLocation where) {
  ConfigNode n;
  n.kind_ = Kind::Sequence;
  n.location_ = std::move(where);
  return n;
}

const std::string& ConfigNode::text() const {
  if (kind_ != Kind::Scalar) throw InputError(location_, "expected a single value");
  return scalar_;
}

static std::string describe(const ConfigNode& n) {
  switch (n.kind()) {
    case ConfigNode::Kind::Null: return "nothing";
    case ConfigNode::Kind::Map: return "a map";
    case ConfigNode::Kind::Sequence: return "a list";
    default: return "'" + n.text() + "'";
  }
}

double ConfigNode::as_double(const std::string& key_path) const {
  if (kind_ == Kind::Scalar && !quoted_) {
    const char* s = scalar_.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s, &end);
    if (end != s && *end == '\0' && errno == 0 && std::isfinite(v)) return v;
  }
  throw InputError(location_, key_path + ": expected a number, got " + describe(*this));
}

long long ConfigNode::as_int(const std::string& key_path) const {
  if (kind_ == Kind::Scalar && !quoted_) {
    const char* s = scalar_.c_str();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s, &end, 10);
    if (end != s && *end == '\0' && errno == 0) return v;
  }
  throw InputError(location_, key_path + ": expected an integer, got " + describe(*this));
}

bool ConfigNode::as_bool(const std::string& key_path) const {
  if (kind_ == Kind::Scalar && !quoted_) {
    if (scalar_ == "true" || scalar_ == "True" || scalar_ == "yes" || scalar_ == "on") return true;
    if (scalar_ == "false" || scalar_ == "False" || scalar_ == "no" || scalar_ == "off") return false;
  }
  throw InputError(location_, key_path + ": expected true or false, got " + describe(*this));
}

std::string ConfigNode::as_string(const std::string& key_path) const {
  if (kind_ == Kind::Scalar) return scalar_;
  throw InputError(location_, key_path + ": expected a text value, got " + describe(*this));
}

std::vector<double> ConfigNode::as_double_list(const std::string& key_path) const {
  if (kind_ != Kind::Sequence)
    throw InputError(location_, key_path + ": expected a list of numbers, got " + describe(*this));
  std::vector<double> out;
  for (std::size_t i = 0; i < seq_.size(); ++i)
    out.push_back(seq_[i].as_double(key_path + "[" + std::to_string(i) + "]"));
  return out;
}

const ConfigNode* ConfigNode::find(const std::string& key) const {
  for (const auto& [k, v] : map_)
    if (k == key) return &v;
  return nullptr;
}

ConfigNode* ConfigNode::find(const std::string& key) {
  for (auto& [k, v] : map_)
    if (k == key) return &v;
  return nullptr;
}

const ConfigNode& ConfigNode::at(const std::string& key) const {
  const ConfigNode* n = find(key);
  if (!n) throw InputError(location_, "missing key '" + key + "'");
  return *n;
}

void ConfigNode::set(const std::string& key, ConfigNode value,
                     std::optional<SourceLocation> key_location) {
  if (kind_ == Kind::Null) kind_ = Kind::Map;
  for (std::size_t i = 0; i < map_.size(); ++i) {
    if (map_[i].first == key) {
      map_[i].second = std::move(value);
      if (key_location) key_locations_[i] = *key_location;
      return;
    }
  }
  key_locations_.push_back(key_location ? *key_location : value.location());
  map_.emplace_back(key, std::move(value));
}

bool ConfigNode::erase(const std::string& key) {
  for (std::size_t i = 0; i < map_.size(); ++i) {
    if (map_[i].first == key) {
      map_.erase(map_.begin() + static_cast<long>(i));
      key_locations_.erase(key_locations_.begin() + static_cast<long>(i));
      return true;
    }
  }
  return false;
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> k;
  for (const auto& e : map_) k.push_back(e.first);
  return k;
}

SourceLocation ConfigNode::key_location(const std::string& key) const {
  for (std::size_t i = 0; i < map_.size(); ++i)
    if (map_[i].first == key) return key_locations_[i];
  return location_;
}

void ConfigNode::require_only(const std::vector<std::string>& allowed,
                              const std::string& what) const {
  if (kind_ == Kind::Null) return;
  if (kind_ != Kind::Map) throw InputError(location_, what + ": expected a map, got " + describe(*this));
  for (const auto& [k, v] : map_) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == k;
    if (!ok)
      throw InputError(key_location(k), what + "." + k + ": unknown key" + did_you_mean(k, allowed));
  }
}

static void emit(YAML::Emitter& out, const ConfigNode& n) {
  switch (n.kind()) {
    case ConfigNode::Kind::Null: out << YAML::Null; break;
    case ConfigNode::Kind::Scalar:
      if (n.quoted()) out << YAML::DoubleQuoted;
      out << n.text();
      break;
    case ConfigNode::Kind::Sequence:
      out << YAML::BeginSeq;
      for (const auto& i : n.items()) emit(out, i);
      out << YAML::EndSeq;
      break;
    case ConfigNode::Kind::Map:
      out << YAML::BeginMap;
      for (const auto& [k, v] : n.entries()) {
        out << YAML::Key << k << YAML::Value;
        emit(out, v);
      }
      out << YAML::EndMap;
      break;
  }
}

std::string ConfigNode::to_yaml() const {
  YAML::Emitter out;
  emit(out, *this);
  return std::string(out.c_str()) + "\n";
}

// ----------------------------------------------------------------- Variables

std::optional<std::string> Variables::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it != values_.end()) return it->second;
  if (const char* env = std::getenv(name.c_str())) return std::string(env);
  return std::nullopt;
}

// Index of the '}' closing the reference whose "${" starts at `open`.
static std::size_t closing_brace(const std::string& s, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (s.compare(i, 2, "${") == 0) {
      ++depth;
      ++i;
    } else if (s[i] == '}') {
      if (--depth == 0) return i;
    }
  }
  return std::string::npos;
}

static bool valid_variable_name(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

static std::string substitute_all(const std::string& text, const Variables& vars,
                                  const SourceLocation& where, int depth) {
  if (depth > 16) throw InputError(where, "variable defaults nest too deeply");
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find("${", i);
    if (open == std::string::npos) {
      out.append(text, i, std::string::npos);
      break;
    }
    out.append(text, i, open - i);
    const std::size_t close = closing_brace(text, open);
    if (close == std::string::npos)
      throw InputError(where, "unterminated variable reference '" + text.substr(open) + "'");
    const std::string body = text.substr(open + 2, close - open - 2);
    const std::size_t bar = body.find('|');
    const std::string name = trim(body.substr(0, bar));
    if (!valid_variable_name(name))
      throw InputError(where, "bad variable name '" + name + "' in '${" + body + "}'");
    if (auto value = vars.get(name)) {
      out += *value;
    } else if (bar != std::string::npos) {
      out += substitute_all(body.substr(bar + 1), vars, where, depth + 1);
    } else {
      throw InputError(where, "variable " + name +
                                  " is not set (set it in the environment or with --var " + name +
                                  "=..., or give a default: ${" + name + "|value})");
    }
    i = close + 1;
  }
  return out;
}

// Position where a YAML comment starts in `line`, or npos.
static std::size_t comment_start(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      if (i == 0 || std::isspace(static_cast<unsigned char>(line[i - 1])) || line[i - 1] == ':' ||
          line[i - 1] == '[' || line[i - 1] == '{' || line[i - 1] == ',')
        quote = c;
    } else if (c == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(line[i - 1])))) {
      return i;
    }
  }
  return std::string::npos;
}

std::string substitute_variables(const std::string& line, const Variables& vars,
                                 const SourceLocation& where) {
  const std::size_t comment = comment_start(line);
  const std::string code = line.substr(0, comment);
  std::string out = substitute_all(code, vars, where, 0);
  if (comment != std::string::npos) out += line.substr(comment);
  return out;
}

// ------------------------------------------------------------------- loading

namespace {

// Far above any pipeline (the largest shipped one has a few hundred values)
// or world file (a city block of buildings has tens of thousands).
constexpr std::size_t kMaxConfigNodes = 2000000;
constexpr int kMaxConfigDepth = 64;
constexpr std::uintmax_t kMaxConfigFileBytes = std::uintmax_t{64} << 20;

struct Loader {
  const Variables& vars;
  std::vector<fs::path> stack;  // files being loaded, for include cycles
  // YAML aliases are expanded into copies: a few lines of anchors referring
  // to anchors would otherwise expand into billions of nodes.
  std::size_t nodes = 0;
  int depth = 0;

  ConfigNode load_file(const fs::path& file, const SourceLocation& from) {
    // A device (/dev/zero) or a folder would be read for ever or not at all.
    std::error_code ec;
    if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
      throw InputError(from, "'" + file.string() + "' is not a regular file");
    if (fs::exists(file, ec) && fs::file_size(file, ec) > kMaxConfigFileBytes)
      throw InputError(from, "'" + file.string() + "' is larger than " +
                                 std::to_string(kMaxConfigFileBytes >> 20) + " MB: not a config file");
    std::ifstream in(file);
    if (!in) throw InputError(from, "cannot read file '" + file.string() + "'");
    std::stringstream ss;
    ss << in.rdbuf();
    return load_text(ss.str(), file);
  }

  ConfigNode load_text(const std::string& text, const fs::path& name) {
    for (const auto& f : stack)
      if (f == name)
        throw InputError(SourceLocation{name.string()}, "file includes itself through $include");
    stack.push_back(name);
    std::string substituted;
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
      ++number;
      substituted += substitute_variables(line, vars, SourceLocation{name.string(), number});
      substituted += '\n';
    }
    YAML::Node root;
    try {
      root = YAML::Load(substituted);
    } catch (const YAML::Exception& e) {
      throw InputError(SourceLocation{name.string(), e.mark.line + 1, e.mark.column + 1},
                       "invalid YAML: " + e.msg);
    }
    ConfigNode out = convert(root, name);
    stack.pop_back();
    return out;
  }

  SourceLocation where(const YAML::Node& n, const fs::path& file) const {
    const YAML::Mark m = n.Mark();
    if (m.is_null()) return SourceLocation{file.string()};
    return SourceLocation{file.string(), m.line + 1, m.column + 1};
  }

  ConfigNode convert(const YAML::Node& n, const fs::path& file) {
    if (++nodes > kMaxConfigNodes)
      throw InputError(where(n, file), "more than " + std::to_string(kMaxConfigNodes) +
                                           " values once YAML aliases are expanded (aliases nested too deep?)");
    if (depth >= kMaxConfigDepth)
      throw InputError(where(n, file), "values nest deeper than " + std::to_string(kMaxConfigDepth) + " levels");
    ++depth;
    ConfigNode out = convert_node(n, file);
    --depth;
    return out;
  }

  ConfigNode convert_node(const YAML::Node& n, const fs::path& file) {
    switch (n.Type()) {
      case YAML::NodeType::Scalar: {
        ConfigNode s = ConfigNode::scalar(n.Scalar(), where(n, file));
        s.set_quoted(n.Tag() == "!");
        if (!s.quoted()) return expand_include(s, file);
        return s;
      }
      case YAML::NodeType::Sequence: {
        ConfigNode seq = ConfigNode::sequence(where(n, file));
        for (const auto& item : n) seq.push_back(convert(item, file));
        return seq;
      }
      case YAML::NodeType::Map: {
        ConfigNode map = ConfigNode::map(where(n, file));
        std::set<std::string> seen;
        for (const auto& kv : n) {
          const std::string key = kv.first.Scalar();
          if (!seen.insert(key).second)
            throw InputError(where(kv.first, file), "key '" + key + "' appears twice");
          ConfigNode value = convert(kv.second, file);
          if (value.is_null()) value.set_location(where(kv.first, file));
          map.set(key, std::move(value), where(kv.first, file));
        }
        return map;
      }
      default: {
        ConfigNode null_node;
        null_node.set_location(where(n, file));
        return null_node;
      }
    }
  }

  ConfigNode expand_include(const ConfigNode& s, const fs::path& file) {
    const std::string& t = s.text();
    const std::string prefix = "$include{";
    if (t.rfind(prefix, 0) != 0) return s;
    if (t.back() != '}') throw InputError(s.location(), "bad include '" + t + "': expected $include{file}");
    fs::path target = t.substr(prefix.size(), t.size() - prefix.size() - 1);
    if (target.is_relative()) target = file.parent_path() / target;
    target = target.lexically_normal();
    return load_file(target, s.location());
  }
};

}  // namespace

ConfigNode load_config_file(const fs::path& file, const Variables& vars) {
  Loader loader{vars, {}};
  return loader.load_file(file, SourceLocation{file.string()});
}

ConfigNode load_config_text(const std::string& text, const fs::path& name, const Variables& vars) {
  Loader loader{vars, {}};
  return loader.load_text(text, name);
}

ConfigNode parse_inline_value(const std::string& text, const SourceLocation& where) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(where, "invalid value '" + text + "': " + e.msg);
  }
  Variables none;
  Loader loader{none, {}};
  ConfigNode out = loader.convert(n, where.file);
  // Every part of an inline value lives at the command-line location.
  std::function<void(ConfigNode&)> relocate = [&](ConfigNode& c) {
    c.set_location(where);
    for (auto& item : c.items()) relocate(item);
  };
  relocate(out);
  if (out.is_map()) {
    ConfigNode fixed = ConfigNode::map(where);
    for (const auto& [k, v] : out.entries()) {
      ConfigNode value = v;
      relocate(value);
      fixed.set(k, value, where);
    }
    out = fixed;
  }
  return out;
}

}  // namespace wallslam::core
