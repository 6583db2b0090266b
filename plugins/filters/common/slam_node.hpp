#pragma once
// The pipeline node around WallSlam, shared by the `ekf` and `cekf` filter
// plugins: they differ only in the backend they hand it (and the backend's
// own parameters).
//
// Per scan: motion(t) -> predict -> publish prior(t) -> walls(t) -> update
// -> publish pose(t). Landmark readings wait for the motion of their time.
// A map goes out every `map_every` scans and at the end of the run, after
// a global update so that it is complete.

#include <deque>
#include <limits>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>

#include "doubled_walls.hpp"
#include "feature_repair.hpp"
#include "ground_truth_anchor.hpp"
#include "heading_bias_observer.hpp"
#include "slam_parameters.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wall_slam.hpp"
#include "wallslam/plugin.hpp"

namespace wallslam::filters {

// Adds the ports and parameters common to every SLAM filter to `spec`.
void add_slam_node_interface(core::PluginSpec& spec);

class SlamNode : public core::Node {
 public:
  using BackendFactory = std::function<std::unique_ptr<FilterBackend>()>;
  SlamNode(core::NodeContext& ctx, const BackendFactory& make_backend);
  void finish() override;

 protected:
  // Hook for backends with timed duties (the compressed filter's periodic
  // global update); called after every scan's update.
  virtual void after_scan(int64_t /*utime*/) {}
  // What the backend adds to metrics.json.
  virtual void backend_metrics(core::NodeMetrics& /*metrics*/) const {}
  const WallSlam& slam() const { return *slam_; }
  void global_update(const std::string& reason);

 private:
  void on_motion(const core::msgs::motion_t& m);
  // The prediction of one motion, its prior, and the scan it opens.
  void process_motion(const core::msgs::motion_t& m);
  bool waiting_for(int64_t utime) const;  // a waiting motion has this time
  void process_waiting_motion();          // the oldest waiting motion, if any
  void predict(const core::msgs::motion_t& m);
  void learn_heading_bias();
  void on_walls(const core::msgs::wall_observations_t& w);
  void on_landmarks(const core::msgs::landmark_observations_t& l);
  void apply_waiting_landmarks();
  void end_scan(int64_t utime);
  void judge_scan(int64_t utime);
  void publish_map(int64_t utime);
  // Every scan's pose smoothed against the final map, out as corrections.
  void smooth_trajectory_at_end();
  // Poses re-estimated, as one message.
  void publish_corrections(const std::vector<core::msgs::pose_t>& poses);
  void write_trace(const UpdateRecord& r);
  void report_repairs();
  std::size_t live_walls() const;
  std::vector<WallSegment2> live_segments() const;  // the live walls' ends, for the map checks
  void repair_metrics(core::NodeMetrics& m) const;

  core::NodeContext& ctx_;
  core::Publisher<core::msgs::pose_prior_t> prior_pub_;
  core::Publisher<core::msgs::pose_t> pose_pub_;
  core::Publisher<core::msgs::map_t> map_pub_;
  core::Publisher<core::msgs::pose_corrections_t> corrections_pub_;
  std::unique_ptr<WallSlam> slam_;
  FeatureRepair repair_;
  std::size_t repairs_reported_ = 0;
  bool outgrown_said_ = false;
  bool walls_wired_ = false, started_ = false;
  int64_t motion_utime_ = 0;    // time of the last prediction
  int64_t pending_pose_ = -1;   // a scan whose walls have not come yet
  // Time of the last motion received (processed or waiting); none yet: the lowest.
  int64_t received_utime_ = std::numeric_limits<int64_t>::min();
  // Motions received while a scan's walls were pending, oldest first.
  std::deque<core::msgs::motion_t> waiting_motions_;
  static constexpr std::size_t kMaxWaitingMotions = 500;
  std::deque<core::msgs::landmark_observations_t> landmarks_;
  GroundTruthAnchor anchor_;
  SlamNodeOptions options_;
  HeadingBiasObserver heading_bias_;
  SlamHealth health_;
  SmootherOptions smoother_;
  int64_t updates_ = 0;  // measurement updates applied before the current scan
  // The scan being processed: its interval, the odometry's share of its
  // turn, and the heading right after its prediction.
  struct ScanTurn {
    double dt = 0, odometry_weight = 1, predicted_heading = 0;
    bool inertial = false;
  } turn_;
  std::unique_ptr<core::io::AtomicOutput> trace_output_;
  std::ofstream trace_;
  int64_t scans_ = 0;
};

}  // namespace wallslam::filters
