#include "terrain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "grid_walk.hpp"
#include "wallslam/error.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/random.hpp"

namespace wallslam::sim {

namespace {

// C1-smooth max(0, x) with a blend of half-width b around 0.
double soft_positive(double x, double b) {
  if (x <= -b) return 0;
  if (x >= b) return x;
  return (x + b) * (x + b) / (4 * b);
}

// 0 to 1 as x goes from 0 to len, linear in between, smooth at both ends.
double soft_ramp(double x, double len, double edge) {
  const double b = std::min(edge / 2, len / 2);
  return (soft_positive(x, b) - soft_positive(x - len, b)) / len;
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// 1 well inside the box, 0 outside, smooth over `edge` inside its border.
double box_weight(const Bounds& b, double edge, double x, double y) {
  const double d = std::min({x - b.xmin, b.xmax - x, y - b.ymin, b.ymax - y});
  return smoothstep(0, edge, d);
}

double ramp_height(const TerrainFeature& f, double x, double y) {
  const Vec2 axis = f.to - f.from;
  const double len = axis.norm();
  const Vec2 dir = axis / len;
  const Vec2 p(x - f.from.x(), y - f.from.y());
  const double u = p.dot(dir);
  double h = f.rise * soft_ramp(u, len, f.edge);
  if (f.half_width > 0) {
    const double v = std::abs(geometry::cross(dir, p));
    h *= 1.0 - smoothstep(f.half_width, f.half_width + f.edge, v);
  }
  return h;
}

double ruts_height(const TerrainFeature& f, double x, double y) {
  const Vec2 axis = f.to - f.from;
  const double len = axis.norm();
  const Vec2 dir = axis / len;
  const Vec2 p(x - f.from.x(), y - f.from.y());
  const double u = p.dot(dir);
  if (u < -1 || u > len + 1) return 0;
  const double v = geometry::cross(dir, p);
  const double a = (v - f.spacing / 2) / f.width, b = (v + f.spacing / 2) / f.width;
  const double along = smoothstep(-1, 0, u) * (1 - smoothstep(len, len + 1, u));
  return -f.depth * along * (std::exp(-a * a) + std::exp(-b * b));
}

// A rough feature's waves, drawn from its seed.
struct Wave {
  double k, cos_dir, sin_dir, phase;
};
constexpr int kWaves = 6;
using Waves = std::array<Wave, kWaves>;

Waves rough_waves(const TerrainFeature& f) {
  core::Rng rng(f.seed);
  Waves waves{};
  for (auto& wave : waves) {
    const double dir = rng.uniform(0, 2 * geometry::kPi);
    const double lambda = f.wavelength * rng.uniform(0.7, 1.4);
    wave.phase = rng.uniform(0, 2 * geometry::kPi);
    wave.k = 2 * geometry::kPi / lambda;
    wave.cos_dir = std::cos(dir);
    wave.sin_dir = std::sin(dir);
  }
  return waves;
}

double rough_height(const TerrainFeature& f, const Waves& waves, double x, double y) {
  const double w = box_weight(f.region, f.edge, x, y);
  if (w <= 0) return 0;
  double h = 0;
  for (const auto& wave : waves) h += std::sin(wave.k * (wave.cos_dir * x + wave.sin_dir * y) + wave.phase);
  return w * f.amplitude * h / std::sqrt(double(kWaves));
}

double feature_height(const TerrainFeature& f, const Waves& waves, double x, double y) {
  using K = TerrainFeature::Kind;
  switch (f.kind) {
    case K::Ramp: return ramp_height(f, x, y);
    case K::Hill: {
      // Beyond 20 radii the bump is below 1e-86 of its height, nothing a
      // float sample holds: skipped, so a city's potholes cost what is near them.
      const double d2 = (Vec2(x, y) - f.center).squaredNorm(), r2 = f.radius * f.radius;
      if (d2 > 400 * r2) return 0;
      return f.height * std::exp(-d2 / (2 * r2));
    }
    case K::Undulation: {
      const double w = box_weight(f.region, f.edge, x, y);
      if (w <= 0) return 0;
      return w * f.amplitude * std::sin(2 * geometry::kPi * x / f.wavelength + f.phase) *
             std::cos(2 * geometry::kPi * y / f.wavelength_y);
    }
    case K::Ruts: return ruts_height(f, x, y);
    case K::Rough: return rough_height(f, waves, x, y);
    case K::Plane: return f.gradient.x() * x + f.gradient.y() * y;
  }
  return 0;
}

// A feature made ready to be sampled many times: its waves drawn once, and
// the box outside which it is exactly zero (everywhere, for the features
// felt everywhere).
struct SampledFeature {
  const TerrainFeature* feature;
  Waves waves{};
  Bounds reach{-1e300, -1e300, 1e300, 1e300};

  explicit SampledFeature(const TerrainFeature& f) : feature(&f) {
    using K = TerrainFeature::Kind;
    if (f.kind == K::Rough) waves = rough_waves(f);
    if (f.kind == K::Rough || f.kind == K::Undulation) reach = f.region;
    if (f.kind == K::Hill) {
      const double r = 20 * f.radius;
      reach = {f.center.x() - r, f.center.y() - r, f.center.x() + r, f.center.y() + r};
    }
  }
  double height(double x, double y) const { return feature_height(*feature, waves, x, y); }
};

struct CsvGrid {
  HeightGridSpec spec;
  std::vector<std::vector<double>> rows;

  explicit CsvGrid(const HeightGridSpec& s) : spec(s) {
    std::ifstream in(s.csv);
    if (!in) throw core::InputError(core::SourceLocation(s.csv.string()), "cannot read height grid");
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.empty() || line[0] == '#') continue;
      std::vector<double> row;
      std::stringstream ss(line);
      std::string cell;
      while (std::getline(ss, cell, ',')) {
        char* end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        if (end == cell.c_str() || !std::isfinite(v))
          throw core::InputError(core::SourceLocation(s.csv.string(), number),
                                 "expected comma-separated heights, got '" + cell + "'");
        row.push_back(v);
      }
      if (!rows.empty() && row.size() != rows.front().size())
        throw core::InputError(core::SourceLocation(s.csv.string(), number),
                               "row has " + std::to_string(row.size()) + " values, the first had " +
                                   std::to_string(rows.front().size()));
      rows.push_back(std::move(row));
    }
    if (rows.size() < 2 || rows.front().size() < 2)
      throw core::InputError(core::SourceLocation(s.csv.string()), "a height grid needs at least 2 x 2 values");
  }

  double at(double x, double y) const {
    const double gx = (x - spec.origin.x()) / spec.resolution, gy = (y - spec.origin.y()) / spec.resolution;
    const int nx = static_cast<int>(rows.front().size()), ny = static_cast<int>(rows.size());
    if (gx < 0 || gy < 0 || gx > nx - 1 || gy > ny - 1) return 0;
    const int ix = std::min(static_cast<int>(gx), nx - 2), iy = std::min(static_cast<int>(gy), ny - 2);
    const double fx = gx - ix, fy = gy - iy;
    return (1 - fy) * ((1 - fx) * rows[iy][ix] + fx * rows[iy][ix + 1]) +
           fy * ((1 - fx) * rows[iy + 1][ix] + fx * rows[iy + 1][ix + 1]);
  }
};

}  // namespace

double analytic_height(const std::vector<TerrainFeature>& features, double x, double y) {
  double h = 0;
  for (const auto& f : features) h += SampledFeature(f).height(x, y);
  return h;
}

Terrain::Terrain(const World& world) : res_(world.terrain_resolution) {
  constexpr double kMargin = 10;
  x0_ = world.bounds.xmin - kMargin;
  y0_ = world.bounds.ymin - kMargin;
  nx_ = static_cast<int>(std::ceil((world.bounds.xmax - world.bounds.xmin + 2 * kMargin) / res_)) + 1;
  ny_ = static_cast<int>(std::ceil((world.bounds.ymax - world.bounds.ymin + 2 * kMargin) / res_)) + 1;
  h_.assign(static_cast<std::size_t>(nx_) * ny_, 0.0f);
  std::vector<CsvGrid> grids;
  for (const auto& g : world.height_grids) grids.emplace_back(g);
  flat_ = world.terrain.empty() && grids.empty();
  if (!flat_) {
    // Row by row, each feature added over the samples it reaches, in the
    // features' order: the sums analytic_height() gives, at the cost of
    // what is near each sample (a city's potholes are many and small).
    std::vector<SampledFeature> sampled(world.terrain.begin(), world.terrain.end());
    std::vector<double> row(static_cast<std::size_t>(nx_));
    for (int iy = 0; iy < ny_; ++iy) {
      const double y = y0_ + iy * res_;
      std::fill(row.begin(), row.end(), 0.0);
      for (const auto& f : sampled) {
        if (y < f.reach.ymin || y > f.reach.ymax) continue;
        const double last = nx_ - 1;
        const int lo = static_cast<int>(std::clamp(std::floor((f.reach.xmin - x0_) / res_), 0.0, last));
        const int hi = static_cast<int>(std::clamp(std::ceil((f.reach.xmax - x0_) / res_), 0.0, last));
        for (int ix = lo; ix <= hi; ++ix) row[static_cast<std::size_t>(ix)] += f.height(x0_ + ix * res_, y);
      }
      for (int ix = 0; ix < nx_; ++ix) {
        double h = row[static_cast<std::size_t>(ix)];
        for (const auto& g : grids) h += g.at(x0_ + ix * res_, y);
        h_[static_cast<std::size_t>(iy) * nx_ + ix] = static_cast<float>(h);
      }
    }
  }
  cnx_ = (nx_ + kCoarse - 2) / (kCoarse - 1);
  cny_ = (ny_ + kCoarse - 2) / (kCoarse - 1);
  cmax_.assign(static_cast<std::size_t>(cnx_) * cny_, -1e30f);
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      // A sample bounds the bilinear patches on both sides of it.
      const float h = h_[static_cast<std::size_t>(iy) * nx_ + ix];
      for (int cy : {iy / (kCoarse - 1), (iy - 1) / (kCoarse - 1)})
        for (int cx : {ix / (kCoarse - 1), (ix - 1) / (kCoarse - 1)}) {
          if (cx < 0 || cy < 0 || cx >= cnx_ || cy >= cny_) continue;
          float& m = cmax_[static_cast<std::size_t>(cy) * cnx_ + cx];
          m = std::max(m, h);
        }
    }
}

double Terrain::sample(int ix, int iy) const {
  ix = std::clamp(ix, 0, nx_ - 1);
  iy = std::clamp(iy, 0, ny_ - 1);
  return h_[static_cast<std::size_t>(iy) * nx_ + ix];
}

double Terrain::height(double x, double y) const {
  if (flat_) return 0;
  const double gx = (x - x0_) / res_, gy = (y - y0_) / res_;
  const int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
  const double fx = gx - ix, fy = gy - iy;
  return (1 - fy) * ((1 - fx) * sample(ix, iy) + fx * sample(ix + 1, iy)) +
         fy * ((1 - fx) * sample(ix, iy + 1) + fx * sample(ix + 1, iy + 1));
}

Eigen::Vector2d Terrain::gradient(double x, double y) const {
  const double e = res_;
  return {(height(x + e, y) - height(x - e, y)) / (2 * e), (height(x, y + e) - height(x, y - e)) / (2 * e)};
}

Attitude Terrain::attitude(double x, double y, double yaw, double wheel_base, double track) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double hx = wheel_base / 2, hy = track / 2;
  auto at = [&](double bx, double by) { return height(x + c * bx - s * by, y + s * bx + c * by); };
  const double fl = at(hx, hy), fr = at(hx, -hy), rl = at(-hx, hy), rr = at(-hx, -hy);
  Attitude a;
  a.z = (fl + fr + rl + rr) / 4;
  // Nose up is negative pitch (R = Rz Ry Rx, x forward, z up).
  a.pitch = -std::atan2((fl + fr) / 2 - (rl + rr) / 2, wheel_base);
  a.roll = std::atan2(((fl + rl) / 2 - (fr + rr) / 2) * std::cos(a.pitch), track);
  return a;
}

double Terrain::cell_max(int cx, int cy) const {
  if (cx < 0 || cy < 0 || cx >= cnx_ || cy >= cny_) return 1e30;
  return cmax_[static_cast<std::size_t>(cy) * cnx_ + cx];
}

std::optional<double> Terrain::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                         double max_s) const {
  const double dxy = std::hypot(d.x(), d.y());
  auto above = [&](double s) { return o.z() + s * d.z() - height(o.x() + s * d.x(), o.y() + s * d.y()); };
  if (flat_) {
    if (d.z() >= 0 || o.z() <= 0) return std::nullopt;
    const double s = -o.z() / d.z();
    return s <= max_s ? std::optional<double>(s) : std::nullopt;
  }
  // March in steps of one grid sample in the horizontal, skipping the
  // coarse cells the ray passes above. The coarse cells are walked by index
  // (Amanatides & Woo), not found again from the position: a ray almost
  // along a cell border would otherwise sit on it, advancing by nothing.
  const double cell = res_ * (kCoarse - 1);
  const double step = dxy > 1e-9 ? res_ / dxy : max_s;
  if (above(0) < 0) return 0.0;
  GridWalk walk(o.x(), o.y(), d.x(), d.y(), x0_, y0_, cell);
  double s = 0;
  while (s < max_s) {
    const double end = std::min(walk.leave(), max_s);
    const double z_low = o.z() + std::min(s * d.z(), end * d.z());
    if (z_low <= cell_max(walk.cx, walk.cy) + 1e-6) {
      while (s < end) {
        const double next = std::min(end, s + step);
        if (above(next) <= 0) {
          double lo = s, hi = next;
          for (int i = 0; i < 20; ++i) {
            const double mid = (lo + hi) / 2;
            (above(mid) > 0 ? lo : hi) = mid;
          }
          return hi;
        }
        s = next;
      }
    }
    s = end;
    walk.step();
  }
  return std::nullopt;
}

}  // namespace wallslam::sim
