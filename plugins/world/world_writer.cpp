#include "world_writer.hpp"

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <sstream>

#include "wallslam/geometry/angles.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::world {

namespace {

// Shortest of "%.2f" without trailing zeros: files that read well and diff
// well, the same bytes on every machine.
std::string num(double x) {
  if (std::abs(x) < 0.005) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

// Built by appending: GCC 12 warns falsely on "literal" + std::string&&.
std::string list(std::initializer_list<double> values) {
  std::string s = "[";
  for (const double v : values) {
    if (s.size() > 1) s += ", ";
    s += num(v);
  }
  return s += "]";
}

std::string point(const Vec2& p) { return list({p.x(), p.y()}); }

std::string points(const std::vector<Vec2>& ps) {
  std::string s = "[";
  for (std::size_t i = 0; i < ps.size(); ++i) (s += i ? ", " : "") += point(ps[i]);
  return s += "]";
}

std::string rect(const Bounds& b) { return list({b.xmin, b.ymin, b.xmax, b.ymax}); }

std::string feature(const TerrainFeature& f) {
  using K = TerrainFeature::Kind;
  switch (f.kind) {
    case K::Ramp:
      return "{ type: ramp, from: " + point(f.from) + ", to: " + point(f.to) + ", rise: " + num(f.rise) +
             ", half_width: " + num(f.half_width) + ", edge: " + num(f.edge) + " }";
    case K::Hill:
      return "{ type: hill, center: " + point(f.center) + ", radius: " + num(f.radius) + ", height: " +
             num(f.height) + " }";
    case K::Undulation:
      return "{ type: undulation, region: " + rect(f.region) + ", amplitude: " + num(f.amplitude) +
             ", wavelength: " + num(f.wavelength) + ", wavelength_y: " + num(f.wavelength_y) +
             ", phase_deg: " + num(geometry::rad2deg(f.phase)) + ", edge: " + num(f.edge) + " }";
    case K::Ruts:
      return "{ type: ruts, from: " + point(f.from) + ", to: " + point(f.to) + ", spacing: " + num(f.spacing) +
             ", width: " + num(f.width) + ", depth: " + num(f.depth) + " }";
    case K::Rough:
      return "{ type: rough, region: " + rect(f.region) + ", amplitude: " + num(f.amplitude) +
             ", wavelength: " + num(f.wavelength) + ", seed: " + std::to_string(f.seed) + ", edge: " +
             num(f.edge) + " }";
    case K::Plane:
      return "{ type: plane, gradient: [" + std::to_string(f.gradient.x()) + ", " +
             std::to_string(f.gradient.y()) + "] }";
  }
  return "{}";
}

void write_terrain(std::ostringstream& o, const World& w) {
  if (w.terrain.empty() && w.height_grids.empty()) return;
  o << "terrain:\n  resolution: " << num(w.terrain_resolution) << "\n";
  if (!w.terrain.empty()) {
    o << "  features:\n";
    for (const auto& f : w.terrain) o << "    - " << feature(f) << "\n";
  }
  if (!w.height_grids.empty()) {
    o << "  grids:\n";
    for (const auto& g : w.height_grids)
      o << "    - { csv: " << core::yaml_quoted(g.csv.string()) << ", origin: " << point(g.origin)
        << ", resolution: " << num(g.resolution) << " }\n";
  }
}

void write_things(std::ostringstream& o, const World& w) {
  if (!w.buildings.empty()) o << "buildings:\n";
  for (const auto& b : w.buildings)
    o << "  - { name: " << core::yaml_quoted(b.name) << ", footprint: " << points(b.footprint) << ", height: " << num(b.height)
      << " }\n";
  if (!w.fences.empty()) o << "fences:\n";
  for (const auto& f : w.fences)
    o << "  - { points: " << points(f.points) << ", height: " << num(f.height) << ", see_through: "
      << num(f.see_through) << " }\n";
  if (!w.vegetation.empty()) o << "vegetation:\n";
  for (const auto& v : w.vegetation)
    o << "  - { region: " << points(v.region) << ", density: " << num(v.density) << ", radius: ["
      << num(v.radius_min) << ", " << num(v.radius_max) << "], height: [" << num(v.height_min) << ", "
      << num(v.height_max) << "], see_through: " << num(v.see_through) << " }\n";
  if (!w.boxes.empty()) o << "boxes:\n";
  for (const auto& b : w.boxes)
    o << "  - { kind: " << core::yaml_quoted(b.kind) << ", center: " << point(b.center) << ", yaw_deg: "
      << num(geometry::rad2deg(b.yaw)) << ", size: [" << num(b.length) << ", " << num(b.width) << ", "
      << num(b.height) << "] }\n";
  if (!w.movers.empty()) o << "movers:\n";
  for (const auto& m : w.movers) {
    o << "  - { name: " << core::yaml_quoted(m.name) << ", size: [" << num(m.length) << ", " << num(m.width) << ", "
      << num(m.height) << "], path: [";
    for (std::size_t i = 0; i < m.path.size(); ++i) {
      const auto& k = m.path[i];
      o << (i ? ", " : "") << "[" << num(k.t) << ", " << num(k.pose.x) << ", " << num(k.pose.y) << ", "
        << num(geometry::rad2deg(k.pose.theta)) << "]";
    }
    o << "] }\n";
  }
  for (const auto* patches : {&w.no_go, &w.surfaces}) {
    if (patches->empty()) continue;
    const bool surface = patches == &w.surfaces;
    o << (surface ? "surfaces:\n" : "no_go:\n");
    for (const auto& p : *patches) {
      o << "  - { name: " << core::yaml_quoted(p.name) << ", region: " << points(p.region);
      if (surface) o << ", turn_slip_scale: " << num(p.turn_slip_scale);
      o << " }\n";
    }
  }
}

}  // namespace

std::string world_yaml(const World& w, const std::string& header) {
  std::ostringstream o;
  if (!header.empty())
    for (const auto& line : core::split(header, '\n')) o << "#" << (line.empty() ? "" : " " + line) << "\n";
  o << "name: " << core::yaml_quoted(w.name) << "\n";
  o << "bounds: " << rect(w.bounds) << "\n";
  o << "start: { x: " << num(w.start.x) << ", y: " << num(w.start.y) << ", yaw_deg: "
    << num(geometry::rad2deg(w.start.theta)) << " }\n";
  o << "seed: " << w.seed << "\n";
  write_terrain(o, w);
  write_things(o, w);
  return o.str();
}

}  // namespace wallslam::world
