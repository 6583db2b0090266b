#pragma once
// The ground: the world's analytic terrain features (and height grids)
// sampled on a regular grid, with bilinear height lookup, surface normals,
// the attitude of a base standing on it, and ray intersection.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim_world.hpp"

namespace wallslam::sim {

// Height of the analytic features at (x, y), without the grid sampling.
double analytic_height(const std::vector<TerrainFeature>& features, double x, double y);

struct Attitude {
  double z = 0, pitch = 0, roll = 0;  // base on the ground; R = Rz(yaw) Ry(pitch) Rx(roll)
};

class Terrain {
 public:
  explicit Terrain(const World& world);

  double height(double x, double y) const;
  Eigen::Vector2d gradient(double x, double y) const;  // (dz/dx, dz/dy)
  // Where a base of the given wheel base and track, heading `yaw`, rests:
  // the plane through its four wheel contacts.
  Attitude attitude(double x, double y, double yaw, double wheel_base, double track) const;
  // First point where the ray o + s d (|d| = 1) meets the ground, s <= max_s.
  std::optional<double> intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_s) const;
  bool flat() const { return flat_; }

 private:
  double cell_max(int cx, int cy) const;
  double sample(int ix, int iy) const;

  double x0_, y0_, res_;
  int nx_, ny_;
  std::vector<float> h_;
  // Coarse cells (kCoarse x kCoarse samples) with their maximum height, so
  // rays skip cells they pass above.
  static constexpr int kCoarse = 16;
  int cnx_, cny_;
  std::vector<float> cmax_;
  bool flat_ = true;
};

}  // namespace wallslam::sim
