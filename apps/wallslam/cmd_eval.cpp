// wallslam eval: trajectory (and map) error metrics as JSON.

#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "wallslam/error.hpp"
#include "wallslam/eval/consistency.hpp"
#include "wallslam/eval/map_metrics.hpp"
#include "wallslam/eval/map_report.hpp"
#include "wallslam/io/json_text.hpp"
#include "wallslam/map/map_file.hpp"
#include "world.hpp"
#include "world_survey.hpp"
#include "wallslam/eval/trajectory.hpp"
#include "wallslam/io/tum.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::app {

namespace {

struct EvalArgs {
  std::vector<std::string> increments, nees_runs;
  std::string map, world, landmarks, gt_mrpt_path;
  double gt_period = 0.1;
  int gt_offset = 0;
  std::string cov_file = "slam_cov.csv";
  std::string est, gt, align = "se2", relations;
  double segment = 10.0, max_dt = 0.05, time_offset = 0;
};

// NEES of the heading increments in dead-reckoning calibration files (one
// file per run): (dtheta - dtheta_true)^2 / var_dtheta.
std::vector<double> increment_nees(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(core::SourceLocation(file), "cannot read");
  std::string line;
  std::getline(in, line);
  const auto header = core::split(line, ',');
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw core::InputError(core::SourceLocation(file, 1), "no column '" + name + "' (a calibration_file of odometry_inertial?)");
  };
  const std::size_t c_est = column("dtheta"), c_var = column("var_dtheta"), c_true = column("dtheta_true");
  std::vector<double> nees;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    const auto f = core::split(line, ',');
    if (f.size() != header.size())
      throw core::InputError(core::SourceLocation(file, number), "expected " + std::to_string(header.size()) + " fields");
    if (f[c_true].empty()) continue;
    const double e = std::stod(f[c_est]) - std::stod(f[c_true]), v = std::stod(f[c_var]);
    if (v > 0) nees.push_back(e * e / v);
  }
  return nees;
}

// An ANEES report as JSON on stdout; `samples` and `anees` name what was
// normalized (increments, poses).
void print_anees(const eval::AneesReport& r, const char* samples, const char* anees) {
  nlohmann::ordered_json j;
  j["runs"] = r.runs;
  j[samples] = r.samples;
  j[anees] = r.anees;
  j["anees_bounds_95"] = {r.overall_bounds.lower, r.overall_bounds.upper};
  j["steps_compared"] = r.steps;
  j["step_anees_bounds_95"] = {r.step_bounds.lower, r.step_bounds.upper};
  j["steps_in_bounds_frac"] = r.fraction_in_bounds;
  std::cout << core::io::json_text(j) << "\n";
}

int run_increments(const EvalArgs& a) {
  std::vector<std::vector<double>> runs;
  for (const auto& f : a.increments) runs.push_back(increment_nees(f));
  print_anees(eval::anees_report(runs, 1), "increments", "increment_anees");
  return kExitOk;
}

// Pose NEES of one run folder: its covariance file against its ground truth.
std::vector<double> pose_nees(const std::filesystem::path& dir, const std::string& cov_file, double max_dt) {
  const auto est = eval::read_pose_covariances(dir / cov_file);
  const auto gt = core::io::read_tum(dir / "ground_truth.tum");
  return eval::pose_nees(est, gt, max_dt);
}

int run_nees(const EvalArgs& a) {
  std::vector<std::vector<double>> runs;
  for (const auto& d : a.nees_runs) runs.push_back(pose_nees(d, a.cov_file, a.max_dt));
  print_anees(eval::anees_report(runs, 3), "poses", "pose_anees");
  return kExitOk;
}

// An MRPT robot path file (x y z yaw pitch roll per line, no times), timed
// to the estimate: row k at the estimate's first time + (k - offset) * period.
std::vector<core::io::StampedPose> read_mrpt_path(const std::string& file, double t0, double period, int offset) {
  std::ifstream in(file);
  if (!in) throw core::InputError(core::SourceLocation(file), "cannot read the robot path");
  std::vector<core::io::StampedPose> out;
  std::string line;
  int number = 0, row = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '%') continue;
    std::istringstream ss(line);
    double v[6];
    for (double& x : v)
      if (!(ss >> x))
        throw core::InputError(core::SourceLocation(file, number), "expected 6 numbers: x y z yaw pitch roll");
    out.push_back(core::io::StampedPose::from_euler(t0 + (row - offset) * period, v[0], v[1], v[2], v[3], v[4], v[5]));
    ++row;
  }
  return out;
}

// `trajectory_motion`: the rigid motion --align gave the estimate (when there is one): the map
// is also evaluated in that frame, as the ATE is.
void map_metrics(const EvalArgs& a, const std::vector<core::io::StampedPose>& gt,
                 const std::optional<geometry::Pose2>& trajectory_motion, nlohmann::ordered_json& j) {
  const map::MapFile m = map::read_map_file(a.map);
  if (!a.landmarks.empty()) {
    const auto lm = eval::landmark_metrics(m, eval::read_mrpt_landmarks(a.landmarks));
    j["landmarks_matched"] = lm.matched;
    j["landmarks_missing"] = lm.missing;
    j["landmark_err_mean_m"] = lm.err_mean;
    j["landmark_err_rmse_m"] = lm.err_rmse;
    j["landmark_err_max_m"] = lm.err_max;
  }
  if (!a.world.empty()) {
    const world::World world = world::load_world(a.world);
    const auto report = eval::survey_report(m, world::survey_scene(world, gt), trajectory_motion);
    for (const auto& [k, v] : report.items()) j[k] = v;
  }
}

int run(const EvalArgs& a) {
  if (!a.increments.empty()) return run_increments(a);
  if (!a.nees_runs.empty()) return run_nees(a);
  nlohmann::ordered_json j;
  auto est = a.est.empty() ? std::vector<core::io::StampedPose>() : core::io::read_tum(a.est);
  for (auto& p : est) p.t += a.time_offset;
  std::vector<core::io::StampedPose> gt;
  std::optional<geometry::Pose2> trajectory_motion;
  if (!a.gt.empty()) gt = core::io::read_tum(a.gt);
  // A trajectory file without a pose is not a result to score.
  const std::string tum_lines = " (expected TUM lines: t x y z qx qy qz qw)";
  if (!a.est.empty() && est.empty())
    throw core::InputError(core::SourceLocation(a.est), "no pose in the estimated trajectory" + tum_lines);
  if (!a.gt.empty() && gt.empty())
    throw core::InputError(core::SourceLocation(a.gt), "no pose in the ground truth" + tum_lines);
  if (!a.gt_mrpt_path.empty() && !est.empty()) gt = read_mrpt_path(a.gt_mrpt_path, est.front().t, a.gt_period, a.gt_offset);
  if (!gt.empty() && !est.empty()) {
    auto pairs = eval::associate(est, gt, a.max_dt);
    if (pairs.empty())
      throw core::InputError(core::SourceLocation(a.est), "no pose has a ground-truth pose within " +
                                                              std::to_string(a.max_dt) + " s (different clocks?)");
    const auto how = eval::parse_alignment(a.align);
    const geometry::Pose2 motion = eval::alignment(pairs, how);
    eval::apply_alignment(pairs, motion);
    if (how != eval::Alignment::None) trajectory_motion = motion;
    const auto ate = eval::absolute_error(pairs);
    const auto rpe = eval::relative_error(pairs, a.segment);
    j["poses_matched"] = ate.poses;
    j["alignment"] = a.align;
    j["ate_rmse_m"] = ate.rmse;
    j["ate_mean_m"] = ate.mean;
    j["ate_max_m"] = ate.max;
    j["final_position_error_m"] = ate.final_position_error;
    j["final_heading_error_deg"] = ate.final_heading_error * 180.0 / geometry::kPi;
    j["rpe_segment_m"] = a.segment;
    j["rpe_segments"] = rpe.segments;
    j["rpe_trans_per_m"] = rpe.trans_per_m;
    j["rpe_rot_deg_per_m"] = rpe.rot_deg_per_m;
    const auto jumps = eval::heading_step_error(pairs, 5.0 * geometry::kPi / 180.0);
    j["heading_step_error_max_deg"] = jumps.max_error * 180.0 / geometry::kPi;
    j["heading_steps_over_5deg"] = jumps.over_threshold;
  }
  if (!a.map.empty()) map_metrics(a, gt, trajectory_motion, j);
  if (!a.relations.empty()) {
    const auto rel = eval::relation_error(est, eval::read_relations(a.relations), a.max_dt);
    j["relations_used"] = rel.used;
    j["relations_skipped"] = rel.skipped;
    j["relations_inverted"] = rel.inverted;
    j["relations_skipped_why"] = {{"no estimate within max_dt of t1", rel.no_pose_at_t1},
                                  {"no estimate within max_dt of t2", rel.no_pose_at_t2}};
    j["relations_trans_mean_m"] = rel.trans_mean;
    j["relations_trans_std_m"] = rel.trans_std;
    j["relations_rot_mean_deg"] = rel.rot_mean;
    j["relations_rot_std_deg"] = rel.rot_std;
  }
  if (j.empty())
    throw core::InputError(core::SourceLocation(!a.est.empty() ? a.est : !a.gt.empty() ? a.gt : std::string("eval")),
                           "nothing to evaluate: give --est with --gt, --gt-mrpt-path, --map or --relations");
  std::cout << core::io::json_text(j) << "\n";
  return kExitOk;
}

}  // namespace

CommandFn add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "Error metrics of an estimated trajectory (and map), as JSON");
  cmd->add_option("--est", args->est, "Estimated trajectory (TUM)")->check(CLI::ExistingFile);
  cmd->add_option("--increments", args->increments,
                  "Dead-reckoning calibration CSVs, one per run: heading-increment NEES against chi-square bounds")
      ->check(CLI::ExistingFile);
  cmd->add_option("--nees-runs", args->nees_runs,
                  "Run folders (each with ground_truth.tum and a pose covariance file): pose ANEES against chi-square bounds")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--cov-file", args->cov_file, "Name of the pose covariance file in each run folder");
  cmd->add_option("--gt", args->gt, "Ground-truth trajectory (TUM)")->check(CLI::ExistingFile);
  cmd->add_option("--align", args->align, "Alignment before ATE: none, first or se2")
      ->check(CLI::IsMember({"none", "first", "se2"}));
  cmd->add_option("--gt-mrpt-path", args->gt_mrpt_path,
                  "Ground truth as an MRPT robot path file (x y z yaw pitch roll per line), timed by --gt-period")
      ->check(CLI::ExistingFile);
  cmd->add_option("--gt-period", args->gt_period, "Seconds between the lines of --gt-mrpt-path")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--gt-offset", args->gt_offset, "Lines of --gt-mrpt-path before the estimate's first pose");
  cmd->add_option("--map", args->map, "Map file (map.json) to evaluate")->check(CLI::ExistingFile);
  cmd->add_option("--world", args->world, "World file: the map against its survey walls (seen from --gt)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--landmarks", args->landmarks, "True landmarks (MRPT ground-truth file): the map's landmarks against them")
      ->check(CLI::ExistingFile);
  cmd->add_option("--relations", args->relations, "Relations file (t1 t2 x y z roll pitch yaw)")->check(CLI::ExistingFile);
  cmd->add_option("--segment", args->segment, "Segment length of the relative pose error (m)")->check(CLI::PositiveNumber);
  cmd->add_option("--max-dt", args->max_dt,
                  "Largest time difference of matched poses (s), against the ground truth and the relations' times")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--time-offset", args->time_offset, "Seconds added to the estimate's times before matching");
  cmd->callback([cmd, args] {
    if (!args->increments.empty() || !args->nees_runs.empty()) return;
    if (!args->map.empty()) {
      if (args->world.empty() && args->landmarks.empty())
        throw CLI::ValidationError("--map", "give what to compare the map with (--world or --landmarks)");
      return;
    }
    if (args->est.empty()) throw CLI::ValidationError("--est", "give the estimated trajectory (--est)");
    if (args->gt.empty() && args->gt_mrpt_path.empty() && args->relations.empty())
      throw CLI::ValidationError("--gt or --relations", "give a ground truth (--gt) or relations (--relations)");
  });
  return [args] { return run(*args); };
}

}  // namespace wallslam::app
