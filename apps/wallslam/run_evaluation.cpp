#include "run_evaluation.hpp"

#include <fstream>
#include <numeric>
#include <sstream>

#include <nlohmann/json.hpp>

#include "wallslam/eval/consistency.hpp"
#include "wallslam/eval/trajectory.hpp"
#include "wallslam/io/tum.hpp"

namespace wallslam::app {

namespace fs = std::filesystem;

namespace {

std::string number(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

void flatten(const nlohmann::json& j, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (prefix.empty() && it.key() == "timing") continue;  // per-stage times: too many columns
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
    }
  } else if (j.is_number()) {
    out[prefix] = number(j.get<double>());
  } else if (j.is_boolean()) {
    out[prefix] = j.get<bool>() ? "1" : "0";
  }
}

void read_json(const fs::path& file, std::map<std::string, std::string>& out) {
  std::ifstream in(file);
  if (!in) return;
  try {
    flatten(nlohmann::json::parse(in), "", out);
  } catch (const std::exception&) {
  }
}

}  // namespace

std::map<std::string, std::string> summarize_run(const fs::path& dir, const std::vector<std::string>& estimates,
                                                 const std::string& align) {
  std::map<std::string, std::string> row;
  read_json(dir / "metrics.json", row);
  if (fs::exists(dir / "metrics.json")) {
    std::ifstream in(dir / "metrics.json");
    try {
      const auto j = nlohmann::json::parse(in);
      for (const char* key : {"real_time_factor", "processing_real_time_factor"})
        if (j.contains(key)) row[key] = number(j[key].get<double>());
    } catch (const std::exception&) {
    }
  }
  std::map<std::string, std::string> explore;
  read_json(dir / "explore_metrics.json", explore);
  for (const auto& [k, v] : explore) row["explore." + k] = v;
  std::map<std::string, std::string> map_eval;
  read_json(dir / "map_eval.json", map_eval);
  for (const auto& [k, v] : map_eval) row[k] = v;

  const fs::path gt = dir / "ground_truth.tum";
  if (!fs::exists(gt)) return row;
  const std::vector<std::string> files = estimates.empty() ? std::vector<std::string>{"trajectory.tum"} : estimates;
  for (const auto& f : files) {
    if (!fs::exists(dir / f)) continue;
    const std::string prefix = files.size() > 1 ? fs::path(f).stem().string() + "." : "";
    try {
      auto pairs = eval::associate(core::io::read_tum(dir / f), core::io::read_tum(gt));
      if (pairs.empty()) continue;
      eval::apply_alignment(pairs, eval::alignment(pairs, eval::parse_alignment(align)));
      const auto ate = eval::absolute_error(pairs);
      const auto rpe = eval::relative_error(pairs);
      row[prefix + "ate_rmse_m"] = number(ate.rmse);
      row[prefix + "ate_mean_m"] = number(ate.mean);
      row[prefix + "ate_max_m"] = number(ate.max);
      row[prefix + "final_heading_error_deg"] = number(ate.final_heading_error * 180 / geometry::kPi);
      row[prefix + "rpe_trans_per_m"] = number(rpe.trans_per_m);
      row[prefix + "rpe_rot_deg_per_m"] = number(rpe.rot_deg_per_m);
      // The filter's own covariance against its error: ~3 (the pose's
      // degrees of freedom) when it is honest, above when overconfident.
      const fs::path cov = dir / (fs::path(f).stem().string() + "_cov.csv");
      if (fs::exists(cov)) {
        const auto nees = eval::pose_nees(eval::read_pose_covariances(cov), core::io::read_tum(gt), 0.05);
        if (!nees.empty())
          row[prefix + "pose_anees"] = number(std::accumulate(nees.begin(), nees.end(), 0.0) / double(nees.size()));
      }
    } catch (const std::exception& e) {
      row[prefix + "eval_error"] = e.what();
    }
  }
  return row;
}

}  // namespace wallslam::app
