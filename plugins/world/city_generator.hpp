#pragma once
// A generated city: streets on a perturbed grid, blocks cut into lots with a
// building on each (rectangles and L shapes, some turned off the grid), parks
// with trees and see-through fences, cars and debris along the kerbs, buses
// that park and later drive away, and rolling, rough ground with holes in
// the streets. The route drives every east-west street, then every
// north-south one (the edge streets twice, as connections), so each block is
// seen from all its sides and every crossing closes a loop.
//   wallslam simulate --generate-city 1000x1000 --buildings 250 --seed 1 -o city.yaml

#include <string>
#include <vector>

#include "world.hpp"

namespace wallslam::world {

struct CityOptions {
  double width = 1000, height = 1000;  // m, the site (centred on the origin)
  int buildings = 250;
  uint64_t seed = 1;
  double block = 90;         // m between street centre lines, on average
  double street_width = 14;  // m, kerb to kerb
  double jitter = 0.15;      // street lines moved by up to this fraction of a block
  double sidewalk = 2;       // m from the kerb to the lots
  double rotated = 0.15;     // fraction of the buildings turned off the street grid
  double parks = 0.08;       // fraction of the blocks left as parks, when lots allow
  double speed = 1.0;        // m/s, the route's cruise speed
};

// The first thing wrong with the options (a sentence naming the option), or "".
std::string check_city_options(const CityOptions& options);

struct City {
  World world;
  std::vector<Vec2> route;  // waypoints, street centre lines
  double route_length() const;
};

// Same options, same city, byte for byte once written. The options must pass
// check_city_options().
City generate_city(const CityOptions& options);

// The route file for a city whose world file is `world_file` (as the route
// file refers to it, e.g. a name next to it).
std::string city_route_yaml(const City& city, const CityOptions& options, const std::string& world_file);

}  // namespace wallslam::world
