#include "feature_repair.hpp"

#include <chrono>
#include <unordered_map>

namespace wallslam::filters {

namespace msgs = core::msgs;

void FeatureRepair::predict(std::unique_ptr<WallSlam>& slam, const msgs::motion_t& m) {
  if (options_.enabled && !outgrown_ && static_cast<double>(slam->backend().state_size()) > options_.max_states) {
    outgrown_ = true;
    checkpoints_.clear();
    history_.clear();
  }
  if (options_.enabled && !outgrown_) {
    checkpoint_if_due(*slam, m.utime, first_input_ + history_.size());
    forget_old(m.utime);
    history_.emplace_back(m);
  }
  slam->predict(m);
}

void FeatureRepair::observe_walls(std::unique_ptr<WallSlam>& slam, const msgs::wall_observations_t& w) {
  slam->observe_walls(w);
  if (keeping()) history_.emplace_back(Walls{w, slam->last_outcome()});
  repair_bad_walls(slam, w.utime);
}

void FeatureRepair::observe_landmarks(std::unique_ptr<WallSlam>& slam, const msgs::landmark_observations_t& l) {
  if (keeping()) history_.emplace_back(l);
  slam->observe_landmarks(l);
}

void FeatureRepair::global_update(std::unique_ptr<WallSlam>& slam) {
  if (keeping()) history_.emplace_back(GlobalUpdate{});
  slam->global_update();
}

void FeatureRepair::checkpoint_if_due(const WallSlam& slam, int64_t utime, std::size_t next_input) {
  if (!checkpoints_.empty() &&
      static_cast<double>(utime - checkpoints_.back().utime) < options_.checkpoint_every_s * 1e6)
    return;
  checkpoints_.push_back({utime, slam.clone(), next_input});
  // Older checkpoints thin out, the gap around each kept under half its
  // age: a long window costs a few copies, and a wall that entered long ago
  // is undone from not much before it.
  for (std::size_t i = 1; i + 1 < checkpoints_.size();) {
    const auto gap = static_cast<double>(checkpoints_[i + 1].utime - checkpoints_[i - 1].utime);
    const auto age = static_cast<double>(utime - checkpoints_[i].utime);
    if (gap < 0.5 * age) checkpoints_.erase(checkpoints_.begin() + static_cast<std::ptrdiff_t>(i));
    else ++i;
  }
}

void FeatureRepair::forget_old(int64_t utime) {
  const double oldest = static_cast<double>(utime) - options_.window_s * 1e6;
  while (checkpoints_.size() > 1 && static_cast<double>(checkpoints_[1].utime) <= oldest) checkpoints_.pop_front();
  while (!checkpoints_.empty() && first_input_ < checkpoints_.front().input) {
    history_.pop_front();
    ++first_input_;
  }
}

void FeatureRepair::repair_bad_walls(std::unique_ptr<WallSlam>& slam, int64_t utime) {
  for (int n = 0; n < options_.max_per_scan; ++n) {
    const std::vector<int> bad = slam->bad_walls();
    if (bad.empty()) return;
    repair(slam, bad.front(), utime);
  }
  // Replays that keep finding more: the rest are only taken out.
  for (int wall : slam->bad_walls()) {
    slam->remove_wall(wall);
    removed_ = slam->removed();
    repairs_.push_back({wall, utime, 0, 0, 0, 0});
  }
}

void FeatureRepair::repair(std::unique_ptr<WallSlam>& slam, int wall, int64_t utime) {
  const auto t0 = std::chrono::steady_clock::now();
  RepairRecord r;
  r.wall = wall;
  r.utime = utime;
  const int64_t entered = slam->walls().at(static_cast<std::size_t>(wall)).created_utime;
  std::size_t k = checkpoints_.size();
  while (k > 0 && checkpoints_[k - 1].utime > entered) --k;
  if (k == 0) {
    slam->remove_wall(wall);
    removed_ = slam->removed();
    repairs_.push_back(r);
    return;
  }
  removed_.push_back(slam->removal_of(wall));
  // Later checkpoints hold the bad wall; the replay takes new ones.
  checkpoints_.resize(k);
  const Checkpoint& back = checkpoints_.back();
  r.seconds_back = static_cast<double>(utime - back.utime) * 1e-6;
  std::unique_ptr<WallSlam> fresh = back.slam->clone();
  fresh->set_removed(removed_);
  const UpdateTrace trace = slam->update_trace();
  fresh->trace_updates(nullptr);  // the trace has these updates already
  const std::size_t from = back.input;
  r.inputs_replayed = static_cast<int64_t>(first_input_ + history_.size() - from);
  r.scans_replayed = replay(*fresh, from);
  fresh->trace_updates(trace);
  slam = std::move(fresh);
  r.cost_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  repairs_.push_back(r);
}

int64_t FeatureRepair::replay(WallSlam& slam, std::size_t from) {
  // Walls up to the checkpoint keep their ids; those started since may not.
  const int base = static_cast<int>(slam.walls().size());
  std::unordered_map<int, int> ids;  // recorded id -> the replay's
  int64_t scans = 0;
  const std::size_t end = first_input_ + history_.size();
  for (std::size_t i = from; i < end; ++i) {
    Input& in = input(i);
    if (auto* m = std::get_if<msgs::motion_t>(&in)) {
      checkpoint_if_due(slam, m->utime, i);
      slam.predict(*m);
    } else if (auto* w = std::get_if<Walls>(&in)) {
      for (auto& o : w->msg.walls)
        if (o.map_id >= base) {
          auto it = ids.find(o.map_id);
          o.map_id = it == ids.end() ? -1 : it->second;
        }
      slam.observe_walls(w->msg);
      const std::vector<int>& now = slam.last_outcome();
      for (std::size_t k = 0; k < now.size() && k < w->outcome.size(); ++k)
        if (w->outcome[k] >= base && now[k] >= 0) ids[w->outcome[k]] = now[k];
      w->outcome = now;
      corrections_.push_back(slam.pose_message(w->msg.utime));
      ++scans;
    } else if (auto* l = std::get_if<msgs::landmark_observations_t>(&in)) {
      slam.observe_landmarks(*l);
    } else {
      slam.global_update();
    }
  }
  return scans;
}

}  // namespace wallslam::filters
