#include "wallslam/map/map_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>

#include "wallslam/error.hpp"
#include "wallslam/io/json_text.hpp"

namespace wallslam::map {

using core::InputError;
using core::SourceLocation;

MapFile map_from_message(const core::msgs::map_t& m) {
  MapFile f;
  f.utime = m.utime;
  f.complete = m.complete != 0;
  f.chain_depth = m.chain_depth;
  f.global_updates = m.global_updates;
  std::unordered_map<int, int> index;
  for (const auto& p : m.points) {
    MapFilePoint q;
    q.id = p.id;
    q.xy = {p.x, p.y};
    q.cov << p.cov[0], p.cov[1], p.cov[1], p.cov[2];
    q.landmark = p.kind == core::msgs::map_point_t::KIND_LANDMARK;
    q.level = p.level;
    q.label = p.label;
    index[p.id] = static_cast<int>(f.points.size());
    f.points.push_back(q);
  }
  for (const auto& w : m.walls) {
    auto a = index.find(w.p0), b = index.find(w.p1);
    if (a == index.end() || b == index.end()) continue;  // not in this map message
    MapFileWall v;
    v.id = w.id;
    v.points[0] = a->second;
    v.points[1] = b->second;
    v.end_real[0] = w.end_real[0] != 0;
    v.end_real[1] = w.end_real[1] != 0;
    v.observations = w.observations;
    f.walls.push_back(v);
  }
  for (const auto& r : m.removed) f.removed.push_back({r.id, {r.x0, r.y0}, {r.x1, r.y1}, r.utime});
  return f;
}

std::string map_to_json(const MapFile& f) {
  nlohmann::ordered_json j;
  j["format"] = "wallslam-map";
  j["version"] = 1;
  j["utime"] = f.utime;
  j["complete"] = f.complete;
  j["chain_depth"] = f.chain_depth;
  j["global_updates"] = f.global_updates;
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& p : f.points) {
    nlohmann::ordered_json q;
    q["id"] = p.id;
    q["x"] = p.xy.x();
    q["y"] = p.xy.y();
    q["cov"] = {p.cov(0, 0), p.cov(0, 1), p.cov(1, 1)};
    q["kind"] = p.landmark ? "landmark" : "wall_end";
    q["level"] = p.level;
    if (p.label >= 0) q["label"] = p.label;
    points.push_back(q);
  }
  j["points"] = points;
  nlohmann::ordered_json walls = nlohmann::ordered_json::array();
  for (const auto& w : f.walls) {
    nlohmann::ordered_json v;
    v["id"] = w.id;
    v["points"] = {w.points[0], w.points[1]};
    v["end_real"] = {w.end_real[0], w.end_real[1]};
    v["observations"] = w.observations;
    walls.push_back(v);
  }
  j["walls"] = walls;
  if (!f.removed.empty()) {
    nlohmann::ordered_json removed = nlohmann::ordered_json::array();
    for (const auto& r : f.removed)
      removed.push_back({{"id", r.id}, {"a", {r.a.x(), r.a.y()}}, {"b", {r.b.x(), r.b.y()}}, {"utime", r.utime}});
    j["removed"] = removed;
  }
  return core::io::json_text(j, 1) + "\n";
}

namespace {

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& where,
                             const std::filesystem::path& file) {
  if (!j.is_object() || !j.contains(key))
    throw InputError(SourceLocation(file.string(), 0, 0, where), std::string("missing key '") + key + "'");
  return j.at(key);
}

double number(const nlohmann::json& j, const char* key, const std::string& where, const std::filesystem::path& file) {
  const auto& v = member(j, key, where, file);
  if (!v.is_number())
    throw InputError(SourceLocation(file.string(), 0, 0, where), std::string("'") + key + "' must be a number");
  return v.get<double>();
}

}  // namespace

static MapFile map_from_json(const nlohmann::json& j, const std::filesystem::path& file);

MapFile read_map_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(SourceLocation(file.string()), "cannot open the map file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(SourceLocation(file.string(), 0, 0, "byte " + std::to_string(e.byte)),
                     "not valid JSON (expected a wallslam map.json)");
  }
  try {
    return map_from_json(j, file);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(SourceLocation(file.string()), std::string("malformed map: ") + e.what());
  }
}

static MapFile map_from_json(const nlohmann::json& j, const std::filesystem::path& file) {
  if (!j.is_object() || j.value("format", "") != "wallslam-map")
    throw InputError(SourceLocation(file.string()), "not a wallslam map (expected \"format\": \"wallslam-map\")");
  MapFile f;
  f.utime = j.value("utime", int64_t{0});
  f.complete = j.value("complete", true);
  f.chain_depth = j.value("chain_depth", 0);
  f.global_updates = j.value("global_updates", 0);
  const auto& points = member(j, "points", "top level", file);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string where = "points[" + std::to_string(i) + "]";
    const auto& p = points[i];
    MapFilePoint q;
    q.id = static_cast<int>(number(p, "id", where, file));
    q.xy = {number(p, "x", where, file), number(p, "y", where, file)};
    const auto& c = member(p, "cov", where, file);
    if (!c.is_array() || c.size() != 3)
      throw InputError(SourceLocation(file.string(), 0, 0, where), "'cov' must be [xx, xy, yy]");
    q.cov << c[0].get<double>(), c[1].get<double>(), c[1].get<double>(), c[2].get<double>();
    q.landmark = p.value("kind", "wall_end") == "landmark";
    q.level = p.value("level", 0);
    q.label = p.value("label", -1);
    f.points.push_back(q);
  }
  const auto& walls = member(j, "walls", "top level", file);
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const std::string where = "walls[" + std::to_string(i) + "]";
    const auto& w = walls[i];
    MapFileWall v;
    v.id = static_cast<int>(number(w, "id", where, file));
    const auto& ps = member(w, "points", where, file);
    if (!ps.is_array() || ps.size() != 2 || !ps[0].is_number_integer() || !ps[1].is_number_integer())
      throw InputError(SourceLocation(file.string(), 0, 0, where), "'points' must be two point indices");
    for (int e = 0; e < 2; ++e) {
      v.points[e] = ps[static_cast<std::size_t>(e)].get<int>();
      if (v.points[e] < 0 || v.points[e] >= static_cast<int>(f.points.size()))
        throw InputError(SourceLocation(file.string(), 0, 0, where),
                         "point index " + std::to_string(v.points[e]) + " is not in 'points' (0.." +
                             std::to_string(f.points.size()) + ")");
    }
    if (w.contains("end_real") && w["end_real"].is_array() && w["end_real"].size() == 2) {
      v.end_real[0] = w["end_real"][0].get<bool>();
      v.end_real[1] = w["end_real"][1].get<bool>();
    }
    v.observations = w.value("observations", 0);
    f.walls.push_back(v);
  }
  if (j.contains("removed")) {
    const auto& removed = j.at("removed");
    for (std::size_t i = 0; i < removed.size(); ++i) {
      const std::string where = "removed[" + std::to_string(i) + "]";
      const auto& r = removed[i];
      MapFileRemovedWall v;
      v.id = static_cast<int>(number(r, "id", where, file));
      for (const char* key : {"a", "b"}) {
        const auto& xy = member(r, key, where, file);
        if (!xy.is_array() || xy.size() != 2 || !xy[0].is_number() || !xy[1].is_number())
          throw InputError(SourceLocation(file.string(), 0, 0, where), std::string("'") + key + "' must be [x, y]");
        (key[0] == 'a' ? v.a : v.b) = {xy[0].get<double>(), xy[1].get<double>()};
      }
      v.utime = r.value("utime", int64_t{0});
      f.removed.push_back(v);
    }
  }
  return f;
}

}  // namespace wallslam::map
