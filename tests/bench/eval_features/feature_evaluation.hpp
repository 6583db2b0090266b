#pragma once
// How well the wall extractor does against the simulator's ground truth:
// scans along a route, each compared with the true vertical faces in the
// scan plane (true pose and tilt).

#include <filesystem>

#include <nlohmann/json.hpp>

namespace wallslam::bench {

struct FeatureEvalOptions {
  std::filesystem::path world, route, robot;
  int scans = 0;            // 0: the whole route
  uint64_t seed = 1;
  bool truth_prior = false; // give the extractor the true pose and survey walls as its prior
  double max_range = 20;    // m: walls counted for recall lie within this
  double min_wall = 2;      // m: and show at least this much of themselves
};

nlohmann::ordered_json evaluate_features(const FeatureEvalOptions& options);

}  // namespace wallslam::bench
