#pragma once
// What a finished run folder says, flattened for a summary row: the numbers
// of metrics.json (and explore_metrics.json), and the trajectory errors of
// its estimates against ground_truth.tum.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wallslam::app {

// Keys like "faults_total", "nodes.slam.counters.walls", "ate_rmse_m" (or
// "<stem>.ate_rmse_m" when several estimates are evaluated).
std::map<std::string, std::string> summarize_run(const std::filesystem::path& dir,
                                                 const std::vector<std::string>& estimates,
                                                 const std::string& align);

}  // namespace wallslam::app
