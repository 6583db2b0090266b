#pragma once
// Everything a ray or the robot's body can hit: building walls, fences,
// boxes (vehicles, debris, benches), plants, moving objects, and the ground.
// Static obstacles sit in a uniform grid, walked cell by cell along a ray,
// so a beam costs what lies near its path, not what the site holds.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "terrain.hpp"
#include "wallslam/random.hpp"
#include "sim_world.hpp"

namespace wallslam::sim {

enum class HitKind { None, Wall, Fence, Box, Plant, Mover, Ground };

struct RayHit {
  double range = 0;   // m along the ray
  HitKind kind = HitKind::None;
  int obstacle = -1;  // static obstacle hit (Scene::obstacle_segment), or -1
};

class Scene {
 public:
  Scene(const World& world, const Terrain& terrain);

  // Casts o + s d (|d| = 1) up to max_range at sim time t. See-through
  // obstacles let the ray pass with their see-through probability, drawn
  // from `rng`.
  RayHit cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range, double t,
              core::Rng& rng) const;

  // Whether a footprint (polygon on the ground) touches any obstacle taller
  // than `clearance` at time t.
  bool collides(const Polygon& footprint, double t, double clearance) const;

  // Static obstacles by index: walls, fence pieces, box sides, plants.
  int obstacles() const { return static_cast<int>(obstacles_.size()); }
  HitKind obstacle_kind(int i) const { return obstacles_[static_cast<std::size_t>(i)].kind; }
  const Segment& obstacle_segment(int i) const { return obstacles_[static_cast<std::size_t>(i)].seg; }

  const Terrain& terrain() const { return terrain_; }
  const World& world() const { return world_; }

 private:
  struct Obstacle {
    HitKind kind;
    Segment seg;           // segments
    Vec2 center{0, 0};     // circles (plants)
    double radius = 0;
    bool circle = false;
    double top = 0;        // absolute height of the top, or
    bool top_above_ground = false;  // `top` is relative to the ground where hit
    double see_through = 0;
  };

  void add(const Obstacle& o);
  std::optional<double> hit_obstacle(const Obstacle& ob, const Vec2& o2, const Vec2& d2, double max_t,
                                     const Eigen::Vector3d& o, double dz_per_t, core::Rng& rng) const;
  int cell_index(int cx, int cy) const { return cy * nx_ + cx; }

  const World& world_;
  const Terrain& terrain_;
  std::vector<Obstacle> obstacles_;
  double x0_, y0_, cell_;
  int nx_, ny_;
  std::vector<std::vector<int>> cells_;
  mutable std::vector<uint32_t> mailbox_;
  mutable uint32_t ray_id_ = 0;
};

}  // namespace wallslam::sim
