#pragma once
// An outdoor site: terrain, buildings (whose outer walls are the survey map),
// fences, vegetation, vehicles and debris, moving objects, low obstacles and
// no-go patches. Loaded from share/worlds/*.yaml with file:line errors.

#include <filesystem>
#include <string>
#include <vector>

#include "wallslam/config.hpp"
#include "wallslam/geometry/polygon.hpp"
#include "wallslam/geometry/pose2.hpp"

namespace wallslam::world {

using geometry::Polygon;
using geometry::Pose2;
using geometry::Segment;
using geometry::Vec2;

struct Bounds {
  double xmin = -50, ymin = -50, xmax = 50, ymax = 50;
  bool contains(const Vec2& p) const {
    return p.x() >= xmin && p.x() <= xmax && p.y() >= ymin && p.y() <= ymax;
  }
};

// One analytic component of the height field (all add up).
struct TerrainFeature {
  enum class Kind { Ramp, Hill, Undulation, Ruts, Rough, Plane };
  Kind kind = Kind::Hill;
  // Ramp: height rises by `rise` from the line through `from` to the line
  // through `to` (both perpendicular to from->to), constant beyond; within
  // `half_width` of the axis (0: everywhere). Blended over `edge` metres.
  Vec2 from{0, 0}, to{0, 0};
  double rise = 0, half_width = 0, edge = 1.0;
  // Hill (or hole, with negative height): Gaussian of radius `radius`.
  Vec2 center{0, 0};
  double radius = 1, height = 0;
  // Undulation / Rough: inside `region` (xmin ymin xmax ymax), blended over edge.
  Bounds region;
  double amplitude = 0, wavelength = 10, wavelength_y = 10, phase = 0;
  uint64_t seed = 1;
  // Ruts: two grooves `spacing` apart along from->to, each `width` wide, `depth` deep.
  double spacing = 1.6, width = 0.3, depth = 0.1;
  // Plane: constant gradient (dz/dx, dz/dy).
  Vec2 gradient{0, 0};
};

struct HeightGridSpec {
  std::filesystem::path csv;  // rows of heights, first row at origin.y
  Vec2 origin{0, 0};
  double resolution = 1.0;
};

struct Building {
  std::string name;
  Polygon footprint;
  double height = 6;
};

struct Fence {
  std::vector<Vec2> points;  // a polyline
  double height = 2.0;
  double see_through = 0.0;  // fraction of beams that pass
};

struct Plant {
  Vec2 center;
  double radius = 0.5, height = 1.5, see_through = 0.3;
};

struct VegetationPatch {
  Polygon region;
  double density = 0.1;  // plants per m^2
  double radius_min = 0.2, radius_max = 0.8;
  double height_min = 0.5, height_max = 2.5;
  double see_through = 0.4;
};

// Vehicles, debris, benches: oriented boxes standing on the ground.
struct Box {
  std::string kind = "debris";
  Vec2 center{0, 0};
  double yaw = 0, length = 1, width = 1, height = 1;
  Polygon outline() const;
};

struct MoverKey {
  double t = 0;
  Pose2 pose;
};

// An object that moves on a timed path (piecewise linear; held before the
// first and after the last key).
struct Mover {
  std::string name;
  double length = 10, width = 2.5, height = 3;
  std::vector<MoverKey> path;
  Box box_at(double t) const;
};

struct Patch {
  std::string name;
  Polygon region;
  double turn_slip_scale = 1.0;  // surfaces only
};

struct World {
  std::string name;
  std::filesystem::path file;
  Bounds bounds;
  Pose2 start;
  std::vector<TerrainFeature> terrain;
  std::vector<HeightGridSpec> height_grids;
  double terrain_resolution = 0.25;  // m, grid the analytic terrain is sampled on
  std::vector<Building> buildings;
  std::vector<Fence> fences;
  std::vector<VegetationPatch> vegetation;
  std::vector<Plant> plants;  // vegetation, generated from the patches and `seed`
  std::vector<Box> boxes;
  std::vector<Mover> movers;
  std::vector<Patch> no_go;
  std::vector<Patch> surfaces;
  uint64_t seed = 1;

  // The survey map: every outer wall of every building.
  std::vector<Segment> survey_walls() const;
};

// Loads and checks a world file. Throws InputError (file:line) for unknown
// keys, bad values, self-intersecting footprints, a start inside an
// obstacle or outside the bounds, ...
World load_world(const std::filesystem::path& file);

}  // namespace wallslam::world
