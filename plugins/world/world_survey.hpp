#pragma once
// A world as the map evaluation sees it: its survey walls, the building
// footprints that block the view, and where the robot looked from. One
// place, so that `wallslam eval --map` and the map_writer's map_eval.json
// measure the same thing.

#include <vector>

#include "wallslam/eval/map_report.hpp"
#include "wallslam/io/tum.hpp"
#include "world.hpp"

namespace wallslam::world {

eval::SurveyScene survey_scene(const World& world, const std::vector<core::io::StampedPose>& truth);

}  // namespace wallslam::world
