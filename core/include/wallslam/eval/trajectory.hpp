#pragma once
// Trajectory error metrics: absolute trajectory error (after an alignment),
// relative pose error per metre travelled, and the relation metric of
// Kümmerle et al. (2009, "On measuring the accuracy of SLAM algorithms").

#include <optional>
#include <string>
#include <vector>

#include "wallslam/geometry/pose2.hpp"
#include "wallslam/io/tum.hpp"

namespace wallslam::eval {

using core::io::StampedPose;

enum class Alignment { None, First, SE2 };
Alignment parse_alignment(const std::string& name);  // throws std::invalid_argument

struct PosePair {
  double t;
  geometry::Pose2 est, gt;
};

// Each estimated pose with the ground-truth pose nearest in time (within
// max_dt seconds; others are skipped).
std::vector<PosePair> associate(const std::vector<StampedPose>& est, const std::vector<StampedPose>& gt,
                                double max_dt = 0.05);

// The transform T applied to the estimate (T * est) that aligns it to the
// ground truth: identity, the one matching the first poses, or the least
// squares rigid motion of the positions (Horn / Umeyama in 2-D).
geometry::Pose2 alignment(const std::vector<PosePair>& pairs, Alignment how);
void apply_alignment(std::vector<PosePair>& pairs, const geometry::Pose2& t);

struct AteStats {
  std::size_t poses = 0;
  double rmse = 0, mean = 0, max = 0;
  double final_position_error = 0;  // m
  double final_heading_error = 0;   // rad, signed est - gt
};
AteStats absolute_error(const std::vector<PosePair>& aligned);

struct RpeStats {
  std::size_t segments = 0;
  double trans_per_m = 0;    // mean translational error per metre of segment
  double rot_deg_per_m = 0;  // mean rotational error (deg) per metre
};
// Over segments of `segment_m` metres of ground-truth travel.
RpeStats relative_error(const std::vector<PosePair>& pairs, double segment_m = 10.0);

// Scan-to-scan heading: how far the estimate's turn between consecutive
// poses differs from the ground truth's (a jump the reference does not have).
struct HeadingStepStats {
  std::size_t steps = 0;
  double max_error = 0;           // rad
  std::size_t over_threshold = 0;  // steps whose error exceeds the threshold
};
HeadingStepStats heading_step_error(const std::vector<PosePair>& pairs, double threshold_rad);

// Relations: "t1 t2 x y z roll pitch yaw" lines, the true motion from the
// pose at t1 to the pose at t2 (in the frame of the first). A line with t2
// before t1 is the same relation the other way round: it is inverted.
struct Relation {
  double t1, t2;
  geometry::Pose2 delta;
  bool inverted = false;  // written with t2 before t1
};
std::vector<Relation> read_relations(const std::filesystem::path& file);  // InputError on bad lines

struct RelationStats {
  std::size_t used = 0, skipped = 0;
  std::size_t inverted = 0;                       // of the used ones
  std::size_t no_pose_at_t1 = 0, no_pose_at_t2 = 0;  // why relations were skipped (both: counted at t1)
  double trans_mean = 0, trans_std = 0;  // m
  double rot_mean = 0, rot_std = 0;      // deg
};
RelationStats relation_error(const std::vector<StampedPose>& est, const std::vector<Relation>& relations,
                             double max_dt = 0.1);

geometry::Pose2 to_pose2(const StampedPose& p);

}  // namespace wallslam::eval
