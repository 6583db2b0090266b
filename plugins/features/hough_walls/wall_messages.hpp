#pragma once
// Wall features to and from the wall_observations_t message.

#include <vector>

#include "scan_points.hpp"
#include "wall_extractor.hpp"
#include "wallslam/messages.hpp"

namespace wallslam::features {

core::msgs::wall_observation_t to_message(const WallFeature& f);

// A wall read back from a message: its line and extent in the scan plane.
struct ObservedWall {
  Line line;                 // scan plane
  Vec2 first{0, 0}, last{0, 0};  // ends of the observed extent (first: lower bearing)
};
ObservedWall from_message(const core::msgs::wall_observation_t& m);

}  // namespace wallslam::features
