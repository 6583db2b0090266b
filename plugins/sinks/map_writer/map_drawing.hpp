#pragma once
// The pictures of a map: walls (real ends marked), landmarks, the estimated
// path and the laser points at it, and, when known, the survey walls of the
// world and the true path (drawn under the estimate). One Figure, written
// as a PNG and as an SVG, so both agree.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "wallslam/map/map_file.hpp"

namespace wallslam::canvas {
class Figure;
}

namespace wallslam::sinks {

struct MapScene {
  std::string title = "Map", subtitle;
  map::MapFile map;
  std::vector<Eigen::Vector2d> path, truth;
  std::vector<Eigen::Vector2d> scan_points;  // raw laser points at the estimated poses
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> survey;  // world walls
  bool covariance = false;  // draw 2-sigma ellipses of the points
  double px_per_m = 4.0;
};

canvas::Figure map_figure(const MapScene& scene);
// False when the file cannot be written.
bool write_map_png(const MapScene& scene, const std::string& file);
bool write_map_svg(const MapScene& scene, const std::string& file);

}  // namespace wallslam::sinks
