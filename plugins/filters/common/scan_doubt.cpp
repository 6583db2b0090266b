#include <Eigen/Cholesky>
#include <cmath>

#include "chi_square.hpp"
#include "wall_slam.hpp"
#include "wallslam/geometry/angles.hpp"

// A scan whose map walls all refuse the pose, by amounts one small pose
// correction explains: the pose's covariance was too small (the turn's
// odometry worse than its profile), not the walls wrong. Without this the
// walls fail for diverged_scans scans, the lost-track guard doubts the
// pose by half a metre, and until two walls at an angle pin it again no new
// wall is mapped (along DP-SLAM's loop5 that was the rest of the run).

namespace wallslam::filters {

void WallSlam::doubt_pose_refused_by_scan(const std::vector<Observation>& obs) {
  if (options_.scan_doubt_max_m <= 0 || !heading_from_odometry_alone() || last_step_ > options_.scan_doubt_max_step ||
      relocalising())
    return;
  std::vector<std::pair<const Observation*, int>> refused;
  std::vector<double> normals;
  for (const Observation& o : obs) {
    const int id = o.msg->map_id;
    if (id < 0 || id >= static_cast<int>(walls_.size()) || walls_[static_cast<std::size_t>(id)].removed) continue;
    const auto f = fit(o, walls_[static_cast<std::size_t>(id)]);
    if (!f) continue;
    if (f->nis <= options_.gate_chi2) return;  // a wall that fits: its update will say
    refused.emplace_back(&o, id);
    normals.push_back(o.msg->alpha);
  }
  if (refused.size() < 2 || !across(normals)) return;
  // The pose correction that explains them best, as their joint innovation
  // covariance weighs them, with the bounds as a prior: what they leave
  // free (a corridor's length) stays near zero. Gauss-Newton's one step.
  const JointFit joint = joint_fit(refused);
  const Eigen::MatrixXd h = joint.h.leftCols<3>();
  const Eigen::LDLT<Eigen::MatrixXd> s(joint.s);
  const double max_shift = options_.scan_doubt_max_m, max_turn = geometry::deg2rad(options_.scan_doubt_max_deg);
  const Eigen::Matrix3d prior =
      Eigen::Vector3d(1 / (max_shift * max_shift), 1 / (max_shift * max_shift), 1 / std::max(1e-12, max_turn * max_turn))
          .asDiagonal();
  const Eigen::Matrix3d a = h.transpose() * s.solve(h) + prior;
  const Eigen::Vector3d delta = a.ldlt().solve(h.transpose() * s.solve(joint.nu));
  const double shift = delta.head<2>().norm(), turn = std::abs(delta.z());
  if (shift > max_shift || turn > max_turn) return;
  // The pose's covariance grown by that correction squared: do the walls
  // then fit together? If not, it is not the pose's error alone.
  const Eigen::Matrix3d grow = Eigen::Vector3d(shift * shift, shift * shift, turn * turn).asDiagonal();
  const Eigen::MatrixXd grown = joint.s + h * grow * h.transpose();
  if (joint.nu.dot(grown.ldlt().solve(joint.nu)) > chi2_999(static_cast<int>(joint.nu.size()))) return;
  grow_pose_doubt(shift, turn);
  ++stats_.scan_doubts;
}

}  // namespace wallslam::filters
