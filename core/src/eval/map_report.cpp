#include "wallslam/eval/map_report.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "wallslam/clock.hpp"
#include "wallslam/eval/trajectory.hpp"

namespace wallslam::eval {

map::MapFile moved_map(const map::MapFile& map, const geometry::Pose2& motion) {
  map::MapFile moved = map;
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(motion.theta).toRotationMatrix();
  for (auto& q : moved.points) {
    q.xy = motion.transform(q.xy);
    q.cov = r * q.cov * r.transpose();
  }
  return moved;
}

std::optional<geometry::Pose2> trajectory_alignment(const std::vector<core::io::StampedPose>& estimate,
                                                    const std::vector<core::io::StampedPose>& truth, double max_dt) {
  const auto pairs = associate(estimate, truth, max_dt);
  if (pairs.empty()) return std::nullopt;
  return alignment(pairs, Alignment::SE2);
}

std::vector<core::io::StampedPose> tum_poses(const std::vector<geometry::StampedPose2>& poses) {
  std::vector<core::io::StampedPose> out;
  out.reserve(poses.size());
  for (const auto& s : poses)
    out.push_back(core::io::StampedPose::from_euler(core::utime_to_seconds(s.utime), s.pose.x, s.pose.y, 0, s.pose.theta, 0, 0));
  return out;
}

std::optional<geometry::Pose2> trajectory_alignment(const std::vector<geometry::StampedPose2>& estimate,
                                                    const std::vector<geometry::StampedPose2>& truth, double max_dt) {
  return trajectory_alignment(tum_poses(estimate), tum_poses(truth), max_dt);
}

namespace {

void put_frame(const SurveyMetrics& s, const std::string& suffix, nlohmann::ordered_json& j) {
  j["map_endpoint_err_median" + suffix + "_m"] = s.endpoint_err_median;
  j["map_endpoint_err_p90" + suffix + "_m"] = s.endpoint_err_p90;
  j["map_coverage" + suffix + "_frac"] = s.coverage();
}

}  // namespace

nlohmann::ordered_json survey_report(const map::MapFile& map, const SurveyScene& scene,
                                     const std::optional<geometry::Pose2>& trajectory_motion,
                                     const SurveyOptions& options) {
  nlohmann::ordered_json j;
  // What the path saw is the same in every frame of the map.
  const std::vector<SurveySample> samples = sample_survey(scene.survey, scene.obstacles, scene.path, options);
  const auto measure = [&](const map::MapFile& m) { return sampled_survey_metrics(m, scene.survey, samples, options); };
  const SurveyMetrics s = measure(map);
  j["map_walls"] = s.map_walls;
  j["map_walls_on_survey"] = s.matched_walls;
  j["map_real_ends"] = s.real_ends;
  put_frame(s, "", j);
  j["survey_length_seen_m"] = s.seen_length;
  j["survey_length_in_range_m"] = s.in_range_length;
  j["map_coverage_in_range_frac"] = s.in_range_coverage();
  if (trajectory_motion) {
    j["map_trajectory_rotation_deg"] = trajectory_motion->theta * 180 / M_PI;
    put_frame(measure(moved_map(map, *trajectory_motion)), "_trajectory_aligned", j);
  }
  const geometry::Pose2 fit = align_map_to_survey(map, scene.survey, options, trajectory_motion);
  j["map_align_rotation_deg"] = fit.theta * 180 / M_PI;
  j["map_align_shift_m"] = fit.position().norm();
  put_frame(measure(moved_map(map, fit)), "_aligned", j);
  return j;
}

std::vector<Eigen::Vector3d> viewpoints(const std::vector<core::io::StampedPose>& truth, double spacing) {
  std::vector<Eigen::Vector3d> path;
  for (const auto& p : truth)
    if (path.empty() || (Eigen::Vector2d(p.x, p.y) - path.back().head<2>()).norm() >= spacing)
      path.emplace_back(p.x, p.y, p.yaw());
  return path;
}

}  // namespace wallslam::eval
