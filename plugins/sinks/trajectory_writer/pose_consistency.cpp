#include "pose_consistency.hpp"

#include <cmath>

#include "wallslam/eval/consistency.hpp"
#include "wallslam/geometry/angles.hpp"

namespace wallslam::sinks {

namespace {
constexpr int64_t kKeepUs = 60'000'000;  // true poses kept this long behind the newest estimate
}  // namespace

void PoseConsistency::add_truth(int64_t utime, const Eigen::Vector3d& pose) { truth_[utime] = pose; }

void PoseConsistency::add_estimate(int64_t utime, const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov) {
  truth_.erase(truth_.begin(), truth_.lower_bound(utime - kKeepUs));
  if (frames_differ_) return;
  const auto it = truth_.find(utime);
  if (it == truth_.end()) return;
  Eigen::Vector3d e = pose - it->second;
  e.z() = geometry::wrap_angle(e.z());
  if (!started_) {
    started_ = true;
    // A filter anchored on the truth starts within dead reckoning's first
    // step of it; one in a frame of its own is anywhere.
    if (e.head<2>().norm() > 0.5 || std::abs(e.z()) > geometry::deg2rad(5)) {
      frames_differ_ = true;
      return;
    }
  }
  const auto nees = eval::nees_of(e, cov);
  if (!nees) return;
  sum_ += nees->pose;
  sum_position_ += nees->position;
  sum_heading_ += nees->heading;
  within_ += nees->pose <= bound_95_;
  ++n_;
}

ConsistencyReport PoseConsistency::report() const {
  ConsistencyReport r;
  r.frames_differ = frames_differ_;
  r.poses = n_;
  if (n_ == 0) return r;
  r.nees = sum_ / n_;
  r.position_nees = sum_position_ / n_;
  r.heading_nees = sum_heading_ / n_;
  r.within_95 = static_cast<double>(within_) / n_;
  return r;
}

}  // namespace wallslam::sinks
