#pragma once
// Bad features undone by going back in time (the paper's future work): the
// front end's inputs since a few recent checkpoints are kept; when a map wall
// is judged bad (WallSlam::bad_walls), the filter goes back to the last
// checkpoint before that wall entered the map, marks the wall removed, and
// replays the recorded motions and observations since then without it. A
// wall older than every checkpoint is only taken out of the map where it is.

#include <cstdint>
#include <deque>
#include <memory>
#include <utility>
#include <variant>
#include <vector>

#include "wall_slam.hpp"

namespace wallslam::filters {

struct RepairOptions {
  bool enabled = true;
  double checkpoint_every_s = 10;  // s of input between the newest copies of the whole state
  double window_s = 300;           // s: how far back a repair can go
  int max_per_scan = 4;            // repairs after one scan (each replay may find another)
  // A copy costs the state's covariance: beyond this many states (about a
  // quarter as many walls) no copies are kept, and bad walls are only taken
  // out of the map.
  double max_states = 2000;
};

// One repair, as metrics.json reports it.
struct RepairRecord {
  int wall = -1;
  int64_t utime = 0;          // the scan after which it was judged bad
  double seconds_back = 0;    // to the checkpoint gone back to (0: removed in place)
  int64_t inputs_replayed = 0, scans_replayed = 0;
  double cost_ms = 0;         // wall time of the replay (not reproducible)
};

class FeatureRepair {
 public:
  explicit FeatureRepair(RepairOptions options) : options_(options) {}

  // The front end's entry points; each may replace `slam` by a repaired one.
  void predict(std::unique_ptr<WallSlam>& slam, const core::msgs::motion_t& m);
  void observe_walls(std::unique_ptr<WallSlam>& slam, const core::msgs::wall_observations_t& w);
  void observe_landmarks(std::unique_ptr<WallSlam>& slam, const core::msgs::landmark_observations_t& l);
  void global_update(std::unique_ptr<WallSlam>& slam);

  const std::vector<RepairRecord>& repairs() const { return repairs_; }
  // The poses of the scans replayed since the last call (the filter's
  // estimate after each, as it would have published it): they replace
  // what went out then.
  std::vector<core::msgs::pose_t> take_corrections() { return std::exchange(corrections_, {}); }
  std::size_t checkpoints() const { return checkpoints_.size(); }
  // The state outgrew max_states: repairs are in place from then on.
  bool outgrown() const { return outgrown_; }

 private:
  struct GlobalUpdate {};
  struct Walls {
    core::msgs::wall_observations_t msg;
    std::vector<int> outcome;  // map wall per observation (WallSlam::last_outcome)
  };
  using Input = std::variant<core::msgs::motion_t, Walls, core::msgs::landmark_observations_t, GlobalUpdate>;
  struct Checkpoint {
    int64_t utime = 0;
    std::unique_ptr<WallSlam> slam;
    std::size_t input = 0;  // index (absolute) of the first input after it
  };

  bool keeping() const { return options_.enabled && !outgrown_; }
  void checkpoint_if_due(const WallSlam& slam, int64_t utime, std::size_t next_input);
  void forget_old(int64_t utime);
  void repair_bad_walls(std::unique_ptr<WallSlam>& slam, int64_t utime);
  void repair(std::unique_ptr<WallSlam>& slam, int wall, int64_t utime);
  // Replays inputs [from, end) into `slam`, translating the walls each
  // observation was proposed for into the replay's ids, and records the
  // replay's outcomes in their place.
  int64_t replay(WallSlam& slam, std::size_t from);
  Input& input(std::size_t absolute) { return history_[absolute - first_input_]; }

  RepairOptions options_;
  std::deque<Input> history_;
  std::size_t first_input_ = 0;  // absolute index of history_.front()
  std::deque<Checkpoint> checkpoints_;
  std::vector<RemovedWall> removed_;
  std::vector<RepairRecord> repairs_;
  std::vector<core::msgs::pose_t> corrections_;
  bool outgrown_ = false;
};

}  // namespace wallslam::filters
