#pragma once
// The simulator works on the world model's types throughout (buildings,
// terrain features, movers), so its namespace sees them unqualified.

#include "world.hpp"

namespace wallslam::sim {
using namespace wallslam::world;
}  // namespace wallslam::sim
