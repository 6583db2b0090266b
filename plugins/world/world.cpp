#include "world.hpp"

#include <cmath>

#include "wallslam/geometry/angles.hpp"
#include "wallslam/random.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::world {

using core::ConfigNode;
using core::InputError;
using geometry::deg2rad;

Polygon Box::outline() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Vec2 ax(c * length / 2, s * length / 2), ay(-s * width / 2, c * width / 2);
  return {center - ax - ay, center + ax - ay, center + ax + ay, center - ax + ay};
}

Box Mover::box_at(double t) const {
  Box b;
  b.kind = "mover";
  b.length = length;
  b.width = width;
  b.height = height;
  Pose2 p = path.front().pose;
  if (t >= path.back().t) {
    p = path.back().pose;
  } else {
    for (std::size_t i = 1; i < path.size(); ++i) {
      if (t < path[i].t) {
        const auto& a = path[i - 1];
        const auto& c = path[i];
        const double u = t <= a.t ? 0.0 : (t - a.t) / (c.t - a.t);
        p.x = a.pose.x + u * (c.pose.x - a.pose.x);
        p.y = a.pose.y + u * (c.pose.y - a.pose.y);
        p.theta = a.pose.theta + u * geometry::angle_diff(c.pose.theta, a.pose.theta);
        break;
      }
    }
  }
  b.center = {p.x, p.y};
  b.yaw = p.theta;
  return b;
}

std::vector<Segment> World::survey_walls() const {
  std::vector<Segment> walls;
  for (const auto& b : buildings)
    for (const auto& e : geometry::polygon_edges(b.footprint)) walls.push_back(e);
  return walls;
}

namespace {

struct Reader {
  std::string path;  // key path for messages

  static double number(const ConfigNode& n, const std::string& path) { return n.as_double(path); }

  static Vec2 point(const ConfigNode& n, const std::string& path) {
    const auto v = n.as_double_list(path);
    if (v.size() != 2) throw InputError(n.location(), path + ": expected a point [x, y]");
    return {v[0], v[1]};
  }

  static std::vector<Vec2> points(const ConfigNode& n, const std::string& path, std::size_t min) {
    if (!n.is_sequence()) throw InputError(n.location(), path + ": expected a list of points [[x, y], ...]");
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < n.items().size(); ++i)
      out.push_back(point(n.items()[i], path + "[" + std::to_string(i) + "]"));
    if (out.size() < min)
      throw InputError(n.location(), path + ": needs at least " + std::to_string(min) + " points");
    return out;
  }

  static Bounds rect(const ConfigNode& n, const std::string& path) {
    const auto v = n.as_double_list(path);
    if (v.size() != 4 || !(v[0] < v[2]) || !(v[1] < v[3]))
      throw InputError(n.location(), path + ": expected [xmin, ymin, xmax, ymax] with min < max");
    return {v[0], v[1], v[2], v[3]};
  }

  static Polygon rect_polygon(const Bounds& b) {
    return {{b.xmin, b.ymin}, {b.xmax, b.ymin}, {b.xmax, b.ymax}, {b.xmin, b.ymax}};
  }

  // A region given either as `rect: [..]` or as a polygon under `key`.
  static Polygon region(const ConfigNode& map, const std::string& key, const std::string& path) {
    if (const ConfigNode* r = map.find("rect")) return rect_polygon(rect(*r, path + ".rect"));
    const ConfigNode* p = map.find(key);
    if (!p) throw InputError(map.location(), path + ": needs '" + key + "' (a polygon) or 'rect'");
    Polygon poly = points(*p, path + "." + key, 3);
    check_simple(poly, *p, path + "." + key);
    return poly;
  }

  static void check_simple(const Polygon& poly, const ConfigNode& where, const std::string& path) {
    if (auto cross = geometry::self_intersection(poly))
      throw InputError(where.location(), path + ": edges " + std::to_string(cross->first) + " and " +
                                             std::to_string(cross->second) +
                                             " cross (the polygon intersects itself)");
    if (std::abs(geometry::polygon_area(poly)) < 1e-6)
      throw InputError(where.location(), path + ": the polygon has no area");
  }

  static double positive(const ConfigNode& map, const char* key, const std::string& path, double dflt) {
    const ConfigNode* v = map.find(key);
    if (!v) return dflt;
    const double x = v->as_double(path + "." + key);
    if (!(x > 0)) throw InputError(v->location(), path + "." + key + ": must be > 0");
    return x;
  }

  static double fraction(const ConfigNode& map, const char* key, const std::string& path, double dflt) {
    const ConfigNode* v = map.find(key);
    if (!v) return dflt;
    const double x = v->as_double(path + "." + key);
    if (x < 0 || x > 1) throw InputError(v->location(), path + "." + key + ": must be between 0 and 1");
    return x;
  }

  static double opt(const ConfigNode& map, const char* key, const std::string& path, double dflt) {
    const ConfigNode* v = map.find(key);
    return v ? v->as_double(path + "." + key) : dflt;
  }

  static const ConfigNode& list(const ConfigNode& root, const char* key) {
    static const ConfigNode empty = ConfigNode::sequence({});
    const ConfigNode* n = root.find(key);
    if (!n || n->is_null()) return empty;
    if (!n->is_sequence()) throw InputError(n->location(), std::string(key) + ": expected a list");
    return *n;
  }
};

TerrainFeature read_feature(const ConfigNode& f, const std::string& path) {
  TerrainFeature t;
  const std::string type = f.at("type").as_string(path + ".type");
  using K = TerrainFeature::Kind;
  if (type == "ramp") {
    f.require_only({"type", "from", "to", "rise", "half_width", "edge"}, path);
    t.kind = K::Ramp;
    t.from = Reader::point(f.at("from"), path + ".from");
    t.to = Reader::point(f.at("to"), path + ".to");
    if ((t.to - t.from).norm() < 1e-6) throw InputError(f.location(), path + ": 'from' and 'to' coincide");
    t.rise = f.at("rise").as_double(path + ".rise");
    t.half_width = Reader::opt(f, "half_width", path, 0.0);
    t.edge = Reader::positive(f, "edge", path, 1.0);
  } else if (type == "hill") {
    f.require_only({"type", "center", "radius", "height"}, path);
    t.kind = K::Hill;
    t.center = Reader::point(f.at("center"), path + ".center");
    t.radius = Reader::positive(f, "radius", path, 1.0);
    t.height = f.at("height").as_double(path + ".height");
  } else if (type == "undulation") {
    f.require_only({"type", "region", "amplitude", "wavelength", "wavelength_y", "phase_deg", "edge"}, path);
    t.kind = K::Undulation;
    t.region = Reader::rect(f.at("region"), path + ".region");
    t.amplitude = f.at("amplitude").as_double(path + ".amplitude");
    t.wavelength = Reader::positive(f, "wavelength", path, 10.0);
    t.wavelength_y = Reader::positive(f, "wavelength_y", path, t.wavelength);
    t.phase = deg2rad(Reader::opt(f, "phase_deg", path, 0.0));
    t.edge = Reader::positive(f, "edge", path, 2.0);
  } else if (type == "ruts") {
    f.require_only({"type", "from", "to", "spacing", "width", "depth"}, path);
    t.kind = K::Ruts;
    t.from = Reader::point(f.at("from"), path + ".from");
    t.to = Reader::point(f.at("to"), path + ".to");
    if ((t.to - t.from).norm() < 1e-6) throw InputError(f.location(), path + ": 'from' and 'to' coincide");
    t.spacing = Reader::positive(f, "spacing", path, 1.6);
    t.width = Reader::positive(f, "width", path, 0.3);
    t.depth = Reader::opt(f, "depth", path, 0.1);
  } else if (type == "rough") {
    f.require_only({"type", "region", "amplitude", "wavelength", "seed", "edge"}, path);
    t.kind = K::Rough;
    t.region = Reader::rect(f.at("region"), path + ".region");
    t.amplitude = f.at("amplitude").as_double(path + ".amplitude");
    t.wavelength = Reader::positive(f, "wavelength", path, 3.0);
    t.seed = static_cast<uint64_t>(f.find("seed") ? f.at("seed").as_int(path + ".seed") : 1);
    t.edge = Reader::positive(f, "edge", path, 2.0);
  } else if (type == "plane") {
    f.require_only({"type", "gradient"}, path);
    t.kind = K::Plane;
    t.gradient = Reader::point(f.at("gradient"), path + ".gradient");
  } else {
    throw InputError(f.at("type").location(),
                     path + ".type: unknown terrain feature '" + type + "'" +
                         core::did_you_mean(type, {"ramp", "hill", "undulation", "ruts", "rough", "plane"}) +
                         "; expected ramp, hill, undulation, ruts, rough or plane");
  }
  return t;
}

void read_terrain(const ConfigNode& root, World& w) {
  const ConfigNode* terrain = root.find("terrain");
  if (!terrain || terrain->is_null()) return;
  terrain->require_only({"resolution", "features", "grids"}, "terrain");
  w.terrain_resolution = Reader::positive(*terrain, "resolution", "terrain", 0.25);
  const ConfigNode& features = Reader::list(*terrain, "features");
  for (std::size_t i = 0; i < features.items().size(); ++i)
    w.terrain.push_back(read_feature(features.items()[i], "terrain.features[" + std::to_string(i) + "]"));
  const ConfigNode& grids = Reader::list(*terrain, "grids");
  for (std::size_t i = 0; i < grids.items().size(); ++i) {
    const ConfigNode& g = grids.items()[i];
    const std::string path = "terrain.grids[" + std::to_string(i) + "]";
    g.require_only({"csv", "origin", "resolution"}, path);
    HeightGridSpec spec;
    spec.csv = g.at("csv").as_string(path + ".csv");
    if (spec.csv.is_relative()) spec.csv = w.file.parent_path() / spec.csv;
    spec.origin = Reader::point(g.at("origin"), path + ".origin");
    spec.resolution = Reader::positive(g, "resolution", path, 1.0);
    w.height_grids.push_back(spec);
  }
}

void generate_plants(World& w) {
  for (std::size_t i = 0; i < w.vegetation.size(); ++i) {
    const auto& patch = w.vegetation[i];
    core::Rng rng(core::derive_seed(w.seed, ("vegetation" + std::to_string(i)).c_str()));
    Bounds box{1e300, 1e300, -1e300, -1e300};
    for (const auto& p : patch.region) {
      box.xmin = std::min(box.xmin, p.x());
      box.ymin = std::min(box.ymin, p.y());
      box.xmax = std::max(box.xmax, p.x());
      box.ymax = std::max(box.ymax, p.y());
    }
    const int n = static_cast<int>(std::lround(patch.density * std::abs(geometry::polygon_area(patch.region))));
    for (int k = 0, tries = 0; k < n && tries < 100 * n + 100; ++tries) {
      const Vec2 c(rng.uniform(box.xmin, box.xmax), rng.uniform(box.ymin, box.ymax));
      if (!geometry::point_in_polygon(c, patch.region)) continue;
      w.plants.push_back({c, rng.uniform(patch.radius_min, patch.radius_max),
                          rng.uniform(patch.height_min, patch.height_max), patch.see_through});
      ++k;
    }
  }
}

void check_start(const ConfigNode& root, const World& w) {
  const Vec2 s(w.start.x, w.start.y);
  const ConfigNode& where = root.at("start");
  if (!w.bounds.contains(s)) throw InputError(where.location(), "start: the robot starts outside the site bounds");
  for (const auto& b : w.buildings)
    if (geometry::point_in_polygon(s, b.footprint) || geometry::distance_to_polygon(s, b.footprint) < 0.6)
      throw InputError(where.location(), "start: the robot starts inside (or against) building '" + b.name + "'");
  for (const auto& b : w.boxes)
    if (geometry::point_in_polygon(s, b.outline()) || geometry::distance_to_polygon(s, b.outline()) < 0.6)
      throw InputError(where.location(), "start: the robot starts inside (or against) a " + b.kind);
  for (const auto& f : w.fences)
    for (std::size_t i = 1; i < f.points.size(); ++i)
      if (geometry::point_segment_distance(s, {f.points[i - 1], f.points[i]}) < 0.6)
        throw InputError(where.location(), "start: the robot starts on a fence");
  for (const auto& p : w.no_go)
    if (geometry::point_in_polygon(s, p.region))
      throw InputError(where.location(), "start: the robot starts in no-go patch '" + p.name + "'");
}

}  // namespace

World load_world(const std::filesystem::path& file) {
  World w;
  w.file = file;
  const ConfigNode root = core::load_config_file(file, core::Variables());
  if (!root.is_map()) throw InputError(core::SourceLocation(file.string()), "a world file is a map");
  root.require_only({"name", "bounds", "start", "seed", "terrain", "buildings", "fences", "vegetation",
                     "boxes", "movers", "no_go", "surfaces"},
                    "world");
  w.name = root.find("name") ? root.at("name").as_string("name") : file.stem().string();
  w.bounds = Reader::rect(root.at("bounds"), "bounds");
  if (const ConfigNode* seed = root.find("seed")) w.seed = static_cast<uint64_t>(seed->as_int("seed"));
  {
    const ConfigNode& s = root.at("start");
    s.require_only({"x", "y", "yaw_deg"}, "start");
    w.start = {s.at("x").as_double("start.x"), s.at("y").as_double("start.y"),
               deg2rad(Reader::opt(s, "yaw_deg", "start", 0.0))};
  }
  read_terrain(root, w);

  const ConfigNode& buildings = Reader::list(root, "buildings");
  for (std::size_t i = 0; i < buildings.items().size(); ++i) {
    const ConfigNode& b = buildings.items()[i];
    const std::string path = "buildings[" + std::to_string(i) + "]";
    b.require_only({"name", "footprint", "rect", "height"}, path);
    Building bld;
    bld.name = b.find("name") ? b.at("name").as_string(path + ".name") : "B" + std::to_string(i + 1);
    bld.footprint = Reader::region(b, "footprint", path + " (" + bld.name + ")");
    bld.height = Reader::positive(b, "height", path, 6.0);
    for (const auto& other : w.buildings)
      for (const auto& e : geometry::polygon_edges(bld.footprint))
        for (const auto& f : geometry::polygon_edges(other.footprint))
          if (geometry::segments_intersect(e, f))
            throw InputError(b.location(), path + " (" + bld.name + "): overlaps building '" + other.name + "'");
    w.buildings.push_back(bld);
  }

  const ConfigNode& fences = Reader::list(root, "fences");
  for (std::size_t i = 0; i < fences.items().size(); ++i) {
    const ConfigNode& f = fences.items()[i];
    const std::string path = "fences[" + std::to_string(i) + "]";
    f.require_only({"points", "height", "see_through"}, path);
    Fence fence;
    fence.points = Reader::points(f.at("points"), path + ".points", 2);
    fence.height = Reader::positive(f, "height", path, 2.0);
    fence.see_through = Reader::fraction(f, "see_through", path, 0.0);
    w.fences.push_back(fence);
  }

  const ConfigNode& veg = Reader::list(root, "vegetation");
  for (std::size_t i = 0; i < veg.items().size(); ++i) {
    const ConfigNode& v = veg.items()[i];
    const std::string path = "vegetation[" + std::to_string(i) + "]";
    v.require_only({"region", "rect", "density", "radius", "height", "see_through"}, path);
    VegetationPatch p;
    p.region = Reader::region(v, "region", path);
    p.density = Reader::positive(v, "density", path, 0.1);
    if (const ConfigNode* r = v.find("radius")) {
      const auto rr = r->as_double_list(path + ".radius");
      if (rr.size() != 2 || !(rr[0] > 0) || rr[1] < rr[0])
        throw InputError(r->location(), path + ".radius: expected [min, max] with 0 < min <= max");
      p.radius_min = rr[0];
      p.radius_max = rr[1];
    }
    if (const ConfigNode* h = v.find("height")) {
      const auto hh = h->as_double_list(path + ".height");
      if (hh.size() != 2 || !(hh[0] > 0) || hh[1] < hh[0])
        throw InputError(h->location(), path + ".height: expected [min, max] with 0 < min <= max");
      p.height_min = hh[0];
      p.height_max = hh[1];
    }
    p.see_through = Reader::fraction(v, "see_through", path, 0.4);
    w.vegetation.push_back(p);
  }

  const ConfigNode& boxes = Reader::list(root, "boxes");
  for (std::size_t i = 0; i < boxes.items().size(); ++i) {
    const ConfigNode& b = boxes.items()[i];
    const std::string path = "boxes[" + std::to_string(i) + "]";
    b.require_only({"kind", "center", "yaw_deg", "size"}, path);
    Box box;
    box.kind = b.find("kind") ? b.at("kind").as_string(path + ".kind") : "debris";
    box.center = Reader::point(b.at("center"), path + ".center");
    box.yaw = deg2rad(Reader::opt(b, "yaw_deg", path, 0.0));
    const auto size = b.at("size").as_double_list(path + ".size");
    if (size.size() != 3 || !(size[0] > 0 && size[1] > 0 && size[2] > 0))
      throw InputError(b.at("size").location(), path + ".size: expected [length, width, height], all > 0");
    box.length = size[0];
    box.width = size[1];
    box.height = size[2];
    w.boxes.push_back(box);
  }

  const ConfigNode& movers = Reader::list(root, "movers");
  for (std::size_t i = 0; i < movers.items().size(); ++i) {
    const ConfigNode& m = movers.items()[i];
    const std::string path = "movers[" + std::to_string(i) + "]";
    m.require_only({"name", "size", "path"}, path);
    Mover mover;
    mover.name = m.find("name") ? m.at("name").as_string(path + ".name") : "mover" + std::to_string(i);
    const auto size = m.at("size").as_double_list(path + ".size");
    if (size.size() != 3 || !(size[0] > 0 && size[1] > 0 && size[2] > 0))
      throw InputError(m.at("size").location(), path + ".size: expected [length, width, height], all > 0");
    mover.length = size[0];
    mover.width = size[1];
    mover.height = size[2];
    const ConfigNode& keys = m.at("path");
    if (!keys.is_sequence() || keys.items().empty())
      throw InputError(keys.location(), path + ".path: expected a list of [t, x, y, yaw_deg]");
    for (std::size_t k = 0; k < keys.items().size(); ++k) {
      const auto v = keys.items()[k].as_double_list(path + ".path[" + std::to_string(k) + "]");
      if (v.size() != 4)
        throw InputError(keys.items()[k].location(), path + ".path[" + std::to_string(k) + "]: expected [t, x, y, yaw_deg]");
      if (!mover.path.empty() && !(v[0] > mover.path.back().t))
        throw InputError(keys.items()[k].location(), path + ".path: times must increase");
      mover.path.push_back({v[0], {v[1], v[2], deg2rad(v[3])}});
    }
    w.movers.push_back(mover);
  }

  for (const char* key : {"no_go", "surfaces"}) {
    const ConfigNode& patches = Reader::list(root, key);
    for (std::size_t i = 0; i < patches.items().size(); ++i) {
      const ConfigNode& p = patches.items()[i];
      const std::string path = std::string(key) + "[" + std::to_string(i) + "]";
      const bool surface = std::string(key) == "surfaces";
      if (surface) p.require_only({"name", "region", "rect", "turn_slip_scale"}, path);
      else p.require_only({"name", "region", "rect"}, path);
      Patch patch;
      patch.name = p.find("name") ? p.at("name").as_string(path + ".name") : key;
      patch.region = Reader::region(p, "region", path);
      if (surface) patch.turn_slip_scale = Reader::positive(p, "turn_slip_scale", path, 1.0);
      (surface ? w.surfaces : w.no_go).push_back(patch);
    }
  }
  generate_plants(w);
  check_start(root, w);
  return w;
}

}  // namespace wallslam::world
