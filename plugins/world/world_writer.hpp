#pragma once
// A world as a world file: the text that load_world() reads back to the same
// world (numbers to the centimetre, plants as the patches they grow from).
// Used by the city generator; any tool that builds worlds can use it.

#include <string>

#include "world.hpp"

namespace wallslam::world {

// `header` is written first, as comment lines (each prefixed with "# ").
std::string world_yaml(const World& world, const std::string& header = "");

}  // namespace wallslam::world
