#pragma once
// map.json: a SLAM map as points with covariance and walls as pairs of
// indices into the point list (a corner is one index used by two walls).
//
// {"format": "wallslam-map", "version": 1, "utime": ..., "complete": true,
//  "chain_depth": 1, "global_updates": 3,
//  "points": [{"id": 7, "x": .., "y": .., "cov": [xx, xy, yy], "kind": "wall_end", "level": 0[, "label": 3]}, ...],
//  "walls":  [{"id": 0, "points": [i, j], "end_real": [true, false], "observations": 12}, ...]
//  [, "removed": [{"id": 5, "a": [x, y], "b": [x, y], "utime": ...}, ...]]}
// "removed": walls the filter judged not there (seen through) and took out.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "wallslam/messages.hpp"

namespace wallslam::map {

struct MapFilePoint {
  int id = -1;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  bool landmark = false;
  int level = 0;
  int label = -1;  // landmarks: the sensor's id for it
};

struct MapFileWall {
  int id = -1;
  int points[2] = {-1, -1};  // indices into MapFile::points
  bool end_real[2] = {false, false};
  int observations = 0;
};

struct MapFileRemovedWall {
  int id = -1;
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  int64_t utime = 0;
};

struct MapFile {
  int64_t utime = 0;
  bool complete = true;
  int chain_depth = 0, global_updates = 0;
  std::vector<MapFilePoint> points;
  std::vector<MapFileWall> walls;
  std::vector<MapFileRemovedWall> removed;

  Eigen::Vector2d end(const MapFileWall& w, int e) const { return points[static_cast<std::size_t>(w.points[e])].xy; }
};

MapFile map_from_message(const core::msgs::map_t& m);
std::string map_to_json(const MapFile& map);
// Throws core::InputError naming the file and the key that is wrong.
MapFile read_map_file(const std::filesystem::path& file);

}  // namespace wallslam::map
