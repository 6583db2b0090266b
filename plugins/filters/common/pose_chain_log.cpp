#include "pose_chain_log.hpp"

namespace wallslam::filters {

void PoseChainLog::start(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov) {
  *this = PoseChainLog{};
  prior_ = pose;
  prior_cov_ = cov;
}

void PoseChainLog::step(int64_t utime, bool moved, const Eigen::Vector3d& delta, const Eigen::Matrix3d& q,
                        double pitch, double roll, const Estimate& previous) {
  if (ScanStep* before = current()) close(*before, previous);
  if (open_.size() >= kBlock) {
    sealed_steps_ += open_.size();
    sealed_.push_back(std::make_shared<const std::vector<ScanStep>>(std::move(open_)));
    open_ = {};
  }
  ScanStep s;
  s.utime = utime;
  s.moved = moved;
  s.delta = delta;
  s.q = q;
  s.pitch = pitch;
  s.roll = roll;
  open_.push_back(std::move(s));
}

void PoseChainLog::add_doubt(const Eigen::Matrix3d& q) {
  if (ScanStep* s = current()) {
    s->q += q;
    s->moved = true;  // a zero motion with this noise
  }
}

void PoseChainLog::wall(const WallSighting& s) {
  if (ScanStep* step = current()) step->walls.push_back(s);
}

void PoseChainLog::end(const EndSighting& s) {
  if (ScanStep* step = current()) step->ends.push_back(s);
}

void PoseChainLog::landmark(const LandmarkSighting& s) {
  if (ScanStep* step = current()) step->landmarks.push_back(s);
}

void PoseChainLog::close(ScanStep& s, const Estimate& e) {
  s.estimate = e.pose;
  s.estimate_cov = e.cov;
  s.lost = e.lost;
}

std::vector<ScanStep> PoseChainLog::steps(const Estimate& now) const {
  std::vector<ScanStep> out;
  out.reserve(size());
  for (const auto& block : sealed_) out.insert(out.end(), block->begin(), block->end());
  out.insert(out.end(), open_.begin(), open_.end());
  if (!out.empty()) close(out.back(), now);
  return out;
}

}  // namespace wallslam::filters
