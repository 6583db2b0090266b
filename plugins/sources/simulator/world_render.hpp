#pragma once
// A top-down picture of a world: terrain shading, buildings, fences,
// vegetation, boxes, no-go patches, moving objects' paths, and a route.

#include <filesystem>
#include <vector>

#include "terrain.hpp"
#include "sim_world.hpp"

namespace wallslam::sim {

void render_world(const World& world, const Terrain& terrain, const std::vector<Vec2>& route,
                  const std::filesystem::path& png, double px_per_m = 5.0);

}  // namespace wallslam::sim
