#pragma once
// A wall map against the survey, as JSON, in up to three frames: as the run
// wrote it; moved by the rigid motion that aligns the estimated trajectory
// with the truth (the frame the ATE is measured in); and fitted onto the
// survey itself. A SLAM map's frame is its own — heading lost before the
// first walls were mapped turns the whole map, which puts far walls a metre
// off a map that is right in itself — so one frame alone does not say how
// good a map is.

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "wallslam/eval/map_metrics.hpp"
#include "wallslam/geometry/stamped_pose2.hpp"
#include "wallslam/io/tum.hpp"

namespace wallslam::eval {

// The map moved rigidly (points and their covariances).
map::MapFile moved_map(const map::MapFile& map, const geometry::Pose2& motion);

// The rigid motion (least squares over positions matched by time) that
// moves the estimated trajectory onto the true one; nothing when no pose
// of one has a pose of the other within `max_dt`.
std::optional<geometry::Pose2> trajectory_alignment(const std::vector<core::io::StampedPose>& estimate,
                                                    const std::vector<core::io::StampedPose>& truth,
                                                    double max_dt = 0.05);
// The same for planar poses as sinks collect them from messages.
std::optional<geometry::Pose2> trajectory_alignment(const std::vector<geometry::StampedPose2>& estimate,
                                                    const std::vector<geometry::StampedPose2>& truth,
                                                    double max_dt = 0.05);
// Planar poses as TUM poses (z, pitch and roll zero).
std::vector<core::io::StampedPose> tum_poses(const std::vector<geometry::StampedPose2>& poses);

struct SurveyScene {
  std::vector<geometry::Segment> survey;     // survey walls
  std::vector<geometry::Polygon> obstacles;  // what blocks the view (building footprints)
  std::vector<Eigen::Vector3d> path;         // where the robot saw from (x, y, heading); empty: all seen
};

// Keys map_walls, map_walls_on_survey, map_real_ends, map_endpoint_err_median_m,
// map_endpoint_err_p90_m, survey_length_seen_m, map_coverage_frac (and the
// in-range pair); with `trajectory_motion` also map_trajectory_rotation_deg
// and the endpoint errors and coverage with the suffix _trajectory_aligned;
// then map_align_rotation_deg, map_align_shift_m and the same with _aligned
// (fitted onto the survey).
nlohmann::ordered_json survey_report(const map::MapFile& map, const SurveyScene& scene,
                                     const std::optional<geometry::Pose2>& trajectory_motion,
                                     const SurveyOptions& options = {});

// The true path thinned to one pose a metre: where the robot looked from.
std::vector<Eigen::Vector3d> viewpoints(const std::vector<core::io::StampedPose>& truth, double spacing = 1.0);

}  // namespace wallslam::eval
