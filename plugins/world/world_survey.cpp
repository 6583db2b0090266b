#include "world_survey.hpp"

namespace wallslam::world {

eval::SurveyScene survey_scene(const World& world, const std::vector<core::io::StampedPose>& truth) {
  eval::SurveyScene scene;
  scene.survey = world.survey_walls();
  for (const auto& b : world.buildings) scene.obstacles.push_back(b.footprint);
  scene.path = eval::viewpoints(truth);
  return scene;
}

}  // namespace wallslam::world
