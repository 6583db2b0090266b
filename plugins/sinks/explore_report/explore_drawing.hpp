#pragma once
// explore.png: the region to explore, the survey walls, the map walls, the
// true and estimated paths, and the explorer's decision points (filled: all
// choices followed, rings: some left open), start and end marked.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "wallslam/geometry/polygon.hpp"
#include "wallslam/map/map_file.hpp"

namespace wallslam::sinks {

struct ExploreScene {
  std::array<double, 4> region{0, 0, 0, 0};  // xmin ymin xmax ymax (all 0: none)
  std::vector<geometry::Segment> survey;
  map::MapFile map;
  std::vector<Eigen::Vector2d> path, truth;
  struct Decision {
    Eigen::Vector2d at;
    int total = 0, open = 0;
  };
  std::vector<Decision> decisions;
  std::string title, subtitle;
  double px_per_m = 4.0;
};

bool write_explore_png(const ExploreScene& scene, const std::string& file);  // false when the file cannot be written

}  // namespace wallslam::sinks
