#include "city_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "wallslam/geometry/angles.hpp"
#include "wallslam/random.hpp"

namespace wallslam::world {

namespace {

using core::Rng;
using geometry::deg2rad;

constexpr int kMaxLotsPerBlock = 6;  // 3 x 2: every lot still faces a street
constexpr double kLotGap = 4;        // m between the lots of a block
constexpr double kEdgeMargin = 8;    // m of open ground outside the edge streets

struct StreetGrid {
  std::vector<double> xs, ys;  // centre lines of the north-south and east-west streets
  int blocks_x() const { return static_cast<int>(xs.size()) - 1; }
  int blocks_y() const { return static_cast<int>(ys.size()) - 1; }
};

int block_count(double extent, double block) { return std::max(1, static_cast<int>(std::lround(extent / block))); }

// Evenly spaced lines from lo to hi, the inner ones moved by up to jitter x pitch.
std::vector<double> street_lines(double lo, double hi, int blocks, double jitter, Rng& rng) {
  std::vector<double> lines;
  const double pitch = (hi - lo) / blocks;
  for (int i = 0; i <= blocks; ++i) {
    double v = lo + i * pitch;
    if (i > 0 && i < blocks) v += rng.uniform(-jitter, jitter) * pitch;
    lines.push_back(v);
  }
  return lines;
}

StreetGrid make_streets(const CityOptions& o, Rng& rng) {
  const double margin = o.street_width / 2 + kEdgeMargin;
  StreetGrid g;
  g.xs = street_lines(-o.width / 2 + margin, o.width / 2 - margin, block_count(o.width - 2 * margin, o.block),
                      o.jitter, rng);
  g.ys = street_lines(-o.height / 2 + margin, o.height / 2 - margin, block_count(o.height - 2 * margin, o.block),
                      o.jitter, rng);
  return g;
}

// The buildable part of block (i, j): inside its four kerbs and sidewalks.
Bounds block_interior(const StreetGrid& g, const CityOptions& o, int i, int j) {
  const double in = o.street_width / 2 + o.sidewalk;
  return {g.xs[i] + in, g.ys[j] + in, g.xs[i + 1] - in, g.ys[j + 1] - in};
}

double span_x(const Bounds& b) { return b.xmax - b.xmin; }
double span_y(const Bounds& b) { return b.ymax - b.ymin; }
Vec2 centre(const Bounds& b) { return {(b.xmin + b.xmax) / 2, (b.ymin + b.ymax) / 2}; }

template <class T>
void shuffle(std::vector<T>& v, Rng& rng) {
  for (int i = static_cast<int>(v.size()) - 1; i > 0; --i) std::swap(v[i], v[rng.index(i + 1)]);
}

// k lots cut from a block as a grid of at most 3 x 2 cells (the 3 along the
// block's longer side), spare cells left as yards.
std::vector<Bounds> cut_lots(const Bounds& block, int k, Rng& rng) {
  if (k <= 0) return {};
  const bool wide = span_x(block) >= span_y(block);
  const double aspect = wide ? span_x(block) / span_y(block) : span_y(block) / span_x(block);
  int along = 1, across = 1;
  if (k <= 2) along = k;
  else if (k == 3 && aspect >= 1.6) along = 3;
  else if (k <= 4) along = across = 2;
  else along = 3, across = 2;
  const int nx = wide ? along : across, ny = wide ? across : along;
  const double cw = (span_x(block) - (nx - 1) * kLotGap) / nx, ch = (span_y(block) - (ny - 1) * kLotGap) / ny;
  std::vector<Bounds> cells;
  for (int v = 0; v < ny; ++v)
    for (int u = 0; u < nx; ++u) {
      const double x0 = block.xmin + u * (cw + kLotGap), y0 = block.ymin + v * (ch + kLotGap);
      cells.push_back({x0, y0, x0 + cw, y0 + ch});
    }
  shuffle(cells, rng);
  cells.resize(static_cast<std::size_t>(k));
  return cells;
}

// A w x h rectangle, or an L (one corner cut away), counter-clockwise about the origin.
Polygon local_outline(double w, double h, bool l_shape, Rng& rng) {
  const double x = w / 2, y = h / 2;
  if (!l_shape) return {{-x, -y}, {x, -y}, {x, y}, {-x, y}};
  const double cx = w * rng.uniform(0.3, 0.55), cy = h * rng.uniform(0.3, 0.55);
  Polygon p{{-x, -y}, {x, -y}, {x, y - cy}, {x - cx, y - cy}, {x - cx, y}, {-x, y}};
  const double sx = rng.bernoulli(0.5) ? 1 : -1, sy = rng.bernoulli(0.5) ? 1 : -1;
  for (auto& v : p) v = Vec2(sx * v.x(), sy * v.y());
  if (sx * sy < 0) std::reverse(p.begin(), p.end());  // a mirror turns the order round
  return p;
}

Building make_building(const Bounds& lot, bool rotated, int number, Rng& rng) {
  const double lw = span_x(lot), lh = span_y(lot);
  double w = std::clamp(lw * rng.uniform(0.6, 0.92), std::min(4.0, lw), lw);
  double h = std::clamp(lh * rng.uniform(0.6, 0.92), std::min(4.0, lh), lh);
  Polygon outline = local_outline(w, h, rng.bernoulli(0.35), rng);
  Vec2 at = centre(lot);
  if (rotated) {
    const double a = deg2rad(rng.uniform(8, 35)) * (rng.bernoulli(0.5) ? 1 : -1);
    const double c = std::abs(std::cos(a)), s = std::abs(std::sin(a));
    const double scale = 0.98 * std::min({1.0, lw / (w * c + h * s), lh / (w * s + h * c)});
    const double ca = std::cos(a), sa = std::sin(a);
    for (auto& v : outline) v = scale * Vec2(ca * v.x() - sa * v.y(), sa * v.x() + ca * v.y());
  } else {
    at += Vec2(rng.uniform(-(lw - w) / 2, (lw - w) / 2), rng.uniform(-(lh - h) / 2, (lh - h) / 2));
  }
  for (auto& v : outline) v += at;
  std::string name = "B";
  name += std::to_string(number);
  return {name, outline, std::round(rng.uniform(4, 16) * 2) / 2};
}

// A street piece between two crossings: its centre line from a to b.
struct StreetPiece {
  Vec2 a, b;
  int line = 0;  // index of its street line; north-south lines after the east-west ones
  Vec2 direction() const { return (b - a).normalized(); }
  Vec2 left() const { return {-direction().y(), direction().x()}; }
};

std::vector<StreetPiece> street_pieces(const StreetGrid& g) {
  std::vector<StreetPiece> pieces;
  for (int j = 0; j <= g.blocks_y(); ++j)
    for (int i = 0; i < g.blocks_x(); ++i) pieces.push_back({{g.xs[i], g.ys[j]}, {g.xs[i + 1], g.ys[j]}, j});
  for (int i = 0; i <= g.blocks_x(); ++i)
    for (int j = 0; j < g.blocks_y(); ++j)
      pieces.push_back({{g.xs[i], g.ys[j]}, {g.xs[i], g.ys[j + 1]}, g.blocks_y() + 1 + i});
  return pieces;
}

double yaw_of(const Vec2& d) { return std::atan2(d.y(), d.x()); }

class CityBuilder {
 public:
  explicit CityBuilder(const CityOptions& o) : o_(o), rng_(o.seed) {}

  City build() {
    grid_ = make_streets(o_, rng_);
    pieces_ = street_pieces(grid_);
    City city;
    city.route = route();
    city.world = base_world();
    lay_blocks(city.world);
    park_buses(city.world, city.route_length() / o_.speed);
    park_cars_and_debris(city.world);
    dig_holes(city.world, city.route_length());
    return city;
  }

 private:
  World base_world() {
    World w;
    std::ostringstream name;
    name << "city_" << std::lround(o_.width) << "x" << std::lround(o_.height) << "_seed" << o_.seed;
    w.name = name.str();
    w.bounds = {-o_.width / 2, -o_.height / 2, o_.width / 2, o_.height / 2};
    w.start = {grid_.xs.front(), grid_.ys.front(), 0.0};
    w.seed = o_.seed;
    w.terrain_resolution = 0.5;
    TerrainFeature rolling;
    rolling.kind = TerrainFeature::Kind::Undulation;
    rolling.region = w.bounds;
    rolling.amplitude = rng_.uniform(0.8, 1.6);
    rolling.wavelength = rng_.uniform(300, 450);
    rolling.wavelength_y = rng_.uniform(300, 450);
    rolling.phase = deg2rad(std::round(rng_.uniform(0, 360)));
    rolling.edge = 2;
    TerrainFeature tilt;
    tilt.kind = TerrainFeature::Kind::Plane;
    tilt.gradient = {std::round(rng_.uniform(-8, 8)) / 1000, std::round(rng_.uniform(-8, 8)) / 1000};
    TerrainFeature rough;
    rough.kind = TerrainFeature::Kind::Rough;
    rough.region = w.bounds;
    rough.amplitude = 0.03;
    rough.wavelength = 4;
    rough.seed = core::derive_seed(o_.seed, "rough") % 1000000;
    rough.edge = 2;
    w.terrain = {rolling, tilt, rough};
    return w;
  }

  void lay_blocks(World& w) {
    const int blocks = grid_.blocks_x() * grid_.blocks_y();
    const int min_building_blocks = (o_.buildings + kMaxLotsPerBlock - 1) / kMaxLotsPerBlock;
    const int parks = std::clamp(static_cast<int>(std::lround(o_.parks * blocks)), 0, blocks - min_building_blocks);
    std::vector<int> order(static_cast<std::size_t>(blocks));
    std::iota(order.begin(), order.end(), 0);
    shuffle(order, rng_);
    const int built = blocks - parks;
    for (int n = 0; n < blocks; ++n) {
      const int b = order[static_cast<std::size_t>(n)];
      const Bounds inner = block_interior(grid_, o_, b % grid_.blocks_x(), b / grid_.blocks_x());
      if (n >= built) {
        lay_park(w, inner);
        continue;
      }
      const int lots = o_.buildings / built + (n < o_.buildings % built ? 1 : 0);
      for (const Bounds& lot : cut_lots(inner, lots, rng_))
        w.buildings.push_back(make_building(lot, rng_.bernoulli(o_.rotated), static_cast<int>(w.buildings.size()) + 1, rng_));
    }
  }

  // Trees and a mound, behind a see-through fence along the park's south side.
  void lay_park(World& w, const Bounds& inner) {
    VegetationPatch trees;
    trees.region = {{inner.xmin + 3, inner.ymin + 3}, {inner.xmax - 3, inner.ymin + 3}, {inner.xmax - 3, inner.ymax - 3},
                    {inner.xmin + 3, inner.ymax - 3}};
    trees.density = 0.015;
    trees.radius_min = 0.4;
    trees.radius_max = 1.2;
    trees.height_min = 1.0;
    trees.height_max = 4.0;
    trees.see_through = 0.4;
    w.vegetation.push_back(trees);
    w.fences.push_back({{{inner.xmin + 2, inner.ymin + 0.5}, {inner.xmax - 2, inner.ymin + 0.5}}, 1.6, 0.6});
    TerrainFeature mound;
    mound.kind = TerrainFeature::Kind::Hill;
    mound.center = centre(inner);
    mound.radius = std::min(span_x(inner), span_y(inner)) / 6;
    mound.height = std::round(rng_.uniform(1.0, 2.5) * 10) / 10;
    w.terrain.push_back(mound);
  }

  // Buses parked at the kerb that drive off along their street, out of the
  // site, some time into the drive; the kerb they leave along has no cars.
  void park_buses(World& w, double route_time) {
    const int buses = std::max(1, o_.buildings / 80);
    for (int n = 0; n < buses; ++n) {
      const int p = rng_.index(static_cast<int>(pieces_.size()));
      const StreetPiece& s = pieces_[static_cast<std::size_t>(p)];
      const double side = rng_.bernoulli(0.5) ? 1 : -1;  // right-hand traffic: the left kerb drives backwards
      const Vec2 heading = side > 0 ? Vec2(-s.direction()) : s.direction();
      const Vec2 at = (s.a + s.b) / 2 + side * (o_.street_width / 2 - 1.75) * s.left();
      const Vec2 exit = at + heading * (o_.width + o_.height);
      const double leave = std::round(rng_.uniform(200, std::max(300.0, 0.7 * route_time)));
      const double yaw = yaw_of(heading);
      w.movers.push_back({"bus" + std::to_string(n + 1), 12, 2.5, 3.2,
                          {{0, {at.x(), at.y(), yaw}},
                           {leave, {at.x(), at.y(), yaw}},
                           {leave + std::round((exit - at).norm() / 6), {exit.x(), exit.y(), yaw}}}});
      bus_lanes_.push_back({s.line, side, at, heading});
    }
  }

  bool in_bus_lane(const StreetPiece& s, double side, const Vec2& p) const {
    for (const auto& lane : bus_lanes_)
      if (lane.line == s.line && lane.side == side && (p - lane.from).dot(lane.heading) > -8) return true;
    return false;
  }

  void park_cars_and_debris(World& w) {
    constexpr double kSlot = 11;  // m of kerb per parked car
    for (const StreetPiece& s : pieces_) {
      const double len = (s.b - s.a).norm();
      for (double u = o_.street_width; u <= len - o_.street_width; u += kSlot)
        for (double side : {-1.0, 1.0}) {
          if (!rng_.bernoulli(0.25)) continue;
          const bool truck = rng_.bernoulli(0.1);
          Box car;
          car.kind = truck ? "truck" : "car";
          car.length = truck ? 7.0 : std::round(rng_.uniform(3.9, 4.8) * 10) / 10;
          car.width = truck ? 2.4 : 1.8;
          car.height = truck ? 2.8 : 1.5;
          car.center = s.a + u * s.direction() + side * (o_.street_width / 2 - car.width / 2 - 0.4) * s.left();
          car.yaw = yaw_of(s.direction()) + deg2rad(std::round(rng_.uniform(-4, 4)));
          if (!in_bus_lane(s, side, car.center)) w.boxes.push_back(car);
        }
      if (rng_.bernoulli(0.15)) {
        Box debris;
        debris.length = std::round(rng_.uniform(0.6, 1.5) * 10) / 10;
        debris.width = std::round(rng_.uniform(0.5, 1.2) * 10) / 10;
        debris.height = std::round(rng_.uniform(0.4, 1.0) * 10) / 10;
        const double side = rng_.bernoulli(0.5) ? 1 : -1;
        debris.center = s.a + rng_.uniform(o_.street_width, std::max(o_.street_width, len - o_.street_width)) * s.direction() +
                        side * (o_.street_width / 2 - 1.0) * s.left();
        debris.yaw = deg2rad(std::round(rng_.uniform(0, 90)));
        if (!in_bus_lane(s, side, debris.center)) w.boxes.push_back(debris);
      }
    }
  }

  // Potholes near the centre lines, one per 300 m of route.
  void dig_holes(World& w, double route_length) {
    const int holes = static_cast<int>(route_length / 300);
    for (int n = 0; n < holes; ++n) {
      const StreetPiece& s = pieces_[static_cast<std::size_t>(rng_.index(static_cast<int>(pieces_.size())))];
      TerrainFeature hole;
      hole.kind = TerrainFeature::Kind::Hill;
      hole.center = s.a + rng_.uniform(0.2, 0.8) * (s.b - s.a) + rng_.uniform(-2, 2) * s.left();
      hole.radius = std::round(rng_.uniform(0.7, 1.2) * 10) / 10;
      hole.height = -std::round(rng_.uniform(0.12, 0.25) * 100) / 100;
      w.terrain.push_back(hole);
    }
  }

  // Every east-west street end to end, stepping along the edge streets, then
  // every north-south one.
  std::vector<Vec2> route() const {
    std::vector<Vec2> pts;
    auto go = [&](double x, double y) {
      if (pts.empty() || (pts.back() - Vec2(x, y)).norm() > 1e-9) pts.emplace_back(x, y);
    };
    bool at_west = true;
    for (double y : grid_.ys) {
      go(at_west ? grid_.xs.front() : grid_.xs.back(), y);
      go(at_west ? grid_.xs.back() : grid_.xs.front(), y);
      at_west = !at_west;
    }
    std::vector<double> columns = grid_.xs;
    if (!at_west) std::reverse(columns.begin(), columns.end());
    bool at_north = true;
    for (double x : columns) {
      go(x, at_north ? grid_.ys.back() : grid_.ys.front());
      go(x, at_north ? grid_.ys.front() : grid_.ys.back());
      at_north = !at_north;
    }
    return pts;
  }

  struct BusLane {
    int line;
    double side;
    Vec2 from, heading;
  };

  const CityOptions& o_;
  Rng rng_;
  StreetGrid grid_;
  std::vector<StreetPiece> pieces_;
  std::vector<BusLane> bus_lanes_;
};

}  // namespace

double City::route_length() const {
  double len = 0;
  for (std::size_t i = 1; i < route.size(); ++i) len += (route[i] - route[i - 1]).norm();
  return len;
}

std::string check_city_options(const CityOptions& o) {
  auto bad = [](double v, double lo, double hi) { return !(v >= lo && v <= hi); };
  if (bad(o.width, 100, 5000) || bad(o.height, 100, 5000))
    return "the site must be 100 m to 5000 m on each side";
  if (bad(o.block, 40, 400)) return "--block must be 40 m to 400 m";
  if (bad(o.street_width, 6, o.block / 3)) return "--street-width must be 6 m to a third of --block";
  if (bad(o.jitter, 0, 0.3)) return "--jitter must be 0 to 0.3 (of a block)";
  if (bad(o.rotated, 0, 1) || bad(o.parks, 0, 1)) return "--rotated and --parks are fractions, 0 to 1";
  if (bad(o.speed, 0.1, 5)) return "--speed must be 0.1 m/s to 5 m/s";
  const double margin = 2 * (o.street_width / 2 + kEdgeMargin);
  const int blocks = block_count(o.width - margin, o.block) * block_count(o.height - margin, o.block);
  if (o.buildings < 1 || o.buildings > kMaxLotsPerBlock * blocks)
    return "--buildings must be 1 to " + std::to_string(kMaxLotsPerBlock * blocks) + " (" +
           std::to_string(kMaxLotsPerBlock) + " per block, " + std::to_string(blocks) + " blocks at this --block)";
  return "";
}

City generate_city(const CityOptions& options) { return CityBuilder(options).build(); }

std::string city_route_yaml(const City& city, const CityOptions& o, const std::string& world_file) {
  std::ostringstream out;
  char line[96];
  out << "# Every east-west street of " << city.world.name << ", then every north-south one ("
      << std::lround(city.route_length()) << " m).\n";
  out << "world: " << world_file << "\n";
  std::snprintf(line, sizeof line, "speed: %.2f\nlookahead: 2.5\nwaypoints:\n", o.speed);
  out << line;
  for (const Vec2& p : city.route) {
    std::snprintf(line, sizeof line, "  - [%.2f, %.2f]\n", p.x(), p.y());
    out << line;
  }
  return out.str();
}

}  // namespace wallslam::world
