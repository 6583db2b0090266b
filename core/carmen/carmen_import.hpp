#pragma once
// A whole log made ready to play or write, the same way for
// `wallslam import-carmen` and the carmen_player source: read, timed
// (carmen_timeline.hpp), the laser's saturation pile-up made "no return"
// unless the max range is forced (range_saturation.hpp), and the odometry
// perturbed by seeded noise when asked (odometry_noise.hpp).

#include <cstdint>
#include <filesystem>

#include "carmen_timeline.hpp"
#include "odometry_noise.hpp"

namespace wallslam::carmen {

struct ImportSettings {
  CarmenReadOptions read;
  TimelineOptions timing;
  OdometryNoise noise = parse_odometry_noise("none");
  uint64_t seed = 1;
};

// Throws core::InputError for a malformed log or one with no record; a
// truncated gzip is not an error here (report.truncated says so).
Timeline import_log(const std::filesystem::path& log, const ImportSettings& settings);

}  // namespace wallslam::carmen
