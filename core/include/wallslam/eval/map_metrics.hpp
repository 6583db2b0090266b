#pragma once
// How good a map is against the truth: wall maps against a world's survey
// walls (which of them the robot could see, which the map has, and how far
// its corners are from the real ones), and landmark maps against the true
// landmark positions.

#include <filesystem>
#include <optional>
#include <vector>

#include "wallslam/geometry/polygon.hpp"
#include "wallslam/geometry/pose2.hpp"
#include "wallslam/map/map_file.hpp"

namespace wallslam::eval {

struct SurveyOptions {
  double sample_step = 0.25;      // m along the survey walls
  double max_range = 40.0;        // m: what the laser reaches
  double fov = 3.14159265358979;  // rad, centred on the heading
  double coverage_distance = 0.3; // m: a survey sample within this of a map wall is mapped
  // A wall is "seen" where the laser samples it densely enough to show a
  // line: beams (this far apart) landing at most max_point_spacing apart.
  double beam_spacing = 0.0174533;  // rad (1 deg)
  double max_point_spacing = 0.3;   // m (the extractor's largest gap inside a wall)
  double match_angle = 0.175;     // rad (10 deg): a map wall this parallel to a survey wall...
  double match_distance = 1.0;    // m: ...and this close to its line is that wall
};

struct SurveyMetrics {
  std::size_t map_walls = 0, matched_walls = 0;   // map walls lying on some survey wall
  std::size_t real_ends = 0;                      // real ends of matched walls, measured
  double endpoint_err_median = 0, endpoint_err_p90 = 0;  // to the survey wall's nearest corner
  double seen_length = 0;                         // m of survey wall the path saw resolved
  double mapped_length = 0;                       // m of that within coverage_distance of a map wall
  double in_range_length = 0;                     // m in range and view at all (resolved or not)
  double in_range_mapped = 0;
  double coverage() const { return seen_length > 0 ? mapped_length / seen_length : 0.0; }
  double in_range_coverage() const { return in_range_length > 0 ? in_range_mapped / in_range_length : 0.0; }
};

// `survey`: the survey walls; `obstacles`: footprints that block the view
// (buildings); `path`: poses (x, y, heading) the robot saw from; an empty
// path counts every survey wall as seen.
SurveyMetrics survey_metrics(const map::MapFile& map, const std::vector<geometry::Segment>& survey,
                             const std::vector<geometry::Polygon>& obstacles,
                             const std::vector<Eigen::Vector3d>& path, const SurveyOptions& options = {});

// The survey walls sampled every `sample_step`, each sample with how well
// the path saw it. It does not depend on the map: sampled once, the survey
// measures several maps (or one map in several frames) at the cost of the
// map test alone.
struct SurveySample {
  geometry::Vec2 p;
  std::size_t wall = 0;  // index into the survey
  double length = 0;     // m of survey wall it stands for
  int view = 0;          // 0 unseen, 1 in range and view, 2 also sampled densely enough to show a line
};
std::vector<SurveySample> sample_survey(const std::vector<geometry::Segment>& survey,
                                        const std::vector<geometry::Polygon>& obstacles,
                                        const std::vector<Eigen::Vector3d>& path, const SurveyOptions& options = {});
SurveyMetrics sampled_survey_metrics(const map::MapFile& map, const std::vector<geometry::Segment>& survey,
                                     const std::vector<SurveySample>& samples, const SurveyOptions& options = {});

// The rigid motion that moves the map's walls onto the survey walls
// (point-to-line ICP over points sampled along the map walls, each matched
// to the nearest survey wall this close and parallel to it). A SLAM map's
// frame is its own: an early heading error turns a map that is right in
// itself; this measures the map apart from its frame. ICP only finds the
// fit near where it starts (a 2.5 degree turn puts walls 100 m away 4 m
// off): with a `hint` (say, the motion that aligns the estimated path with
// the true one) it also starts from there and keeps the fit more of the map
// supports.
geometry::Pose2 align_map_to_survey(const map::MapFile& map, const std::vector<geometry::Segment>& survey,
                                    const SurveyOptions& options = {},
                                    const std::optional<geometry::Pose2>& hint = std::nullopt);

struct LandmarkTruth {
  int id = -1;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
};
// MRPT's landmark ground-truth files (kf-slam_demo_ground_truth.txt): one
// landmark per line, x y z first and its id last. Throws core::InputError.
std::vector<LandmarkTruth> read_mrpt_landmarks(const std::filesystem::path& file);

struct LandmarkMetrics {
  std::size_t matched = 0, missing = 0;  // true landmarks found in the map by label, or not
  double err_mean = 0, err_rmse = 0, err_max = 0;
};
LandmarkMetrics landmark_metrics(const map::MapFile& map, const std::vector<LandmarkTruth>& truth);

}  // namespace wallslam::eval
