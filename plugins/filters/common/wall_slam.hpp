#pragma once
// The SLAM front end shared by the EKF and the compressed EKF: it predicts
// with the dead-reckoned motion, associates the walls (and point landmarks)
// of each scan with the map, updates with their lines and real endpoints,
// starts new walls (sharing corner points), and answers for the prior, the
// pose and the map. The estimator itself is a FilterBackend.
//
// Map model (paper §V): the map is a set of points; a wall is a pair of
// point ids; a corner is one point shared by two walls, so observing one
// wall moves the other through the shared point.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "filter_backend.hpp"
#include "measurement_models.hpp"
#include "pose_chain_log.hpp"
#include "trajectory_smoother.hpp"
#include "wall_grid.hpp"
#include "wallslam/messages.hpp"

namespace wallslam::filters {

// Every field is a parameter of the SLAM filters (slam_parameters.cpp binds
// them); these defaults are the pipelines' defaults.
struct WallSlamOptions {
  InitMethod init = InitMethod::Full;
  double large_variance = 100.0;     // m^2, for InitMethod::LargeVariance
  double gate_chi2 = 13.8;           // walls: 2-dof gate (99.9 %)
  double bearing_gate_chi2 = 10.8;   // endpoints: 1-dof gate (99.9 %)
  double rho_noise_floor = 0.01;     // m, added (as sigma) to each line's own covariance
  double alpha_noise_floor_deg = 0.11;
  double unseen_end_sigma = 1.0;     // m along the wall, for ends not seen as real
  bool use_endpoints = true;         // update with the bearings of real ends
  bool extend_walls = true;          // move a wall's open ends out to what was seen
  double extend_margin = 0.2;        // m: only when seen this far beyond
  double min_new_wall_length = 1.0;  // m
  double corner_reuse_distance = 1.0;// m: a corner joins an existing endpoint this close
  double association_overlap = 3.0;  // m: an observed extent may lie this far off a map wall's
  // Innovations beyond these are no match whatever the covariance says: a
  // filter that has lost its heading makes everything fit its gate.
  double max_innovation_m = 1.5;
  double max_innovation_deg = 15.0;
  // Walls found by the nearest-neighbour search: two candidates inside the
  // gate are an ambiguity, and the observation is not used.
  bool skip_ambiguous = true;
  // A scan's associations must be jointly compatible (stacked innovation
  // against its joint covariance, chi-square 99.9 %); the worst one is
  // dropped until they are.
  bool joint_compatibility = true;
  // An observation that fits a wall another observation of the scan has
  // matched (the two sides of a door, a wall behind a parked car) is merged
  // into that one: one observation per wall, and both pieces' information.
  bool fuse_pieces = true;
  // A pose this uncertain (position sigma, m) fits almost any single wall:
  // its associations count only when they hold two walls at least
  // `relocalise_min_angle_deg` apart, which pin the pose together.
  double relocalise_sigma = 1.0;
  double relocalise_min_angle_deg = 30.0;
  // Seconds of data spent so before mapping goes on from the uncertain pose
  // (0: never): where nothing mapped can pin the pose (a long street seen
  // for the first time), holding new walls back would stop the map for good.
  double relocalise_patience_s = 30.0;
  // A filter that has lost track: this many scans in a row in which the
  // extractor found at least two of the prior's walls, at an angle to each
  // other or on both sides of the laser (normals relocalise_min_angle_deg
  // apart), and not one of them fitted (0: never judged). It says so, and its pose covariance grows by
  // `diverged_position_sigma` (position) and `diverged_heading_sigma_deg`:
  // often enough for the map's walls to fit again. Each further time with
  // no update between, the position's doubles, up to relocalise_sigma,
  // where the relocalisation guard holds new walls back until the map pins
  // the pose again, instead of writing walls that cross the buildings.
  int diverged_scans = 10;
  // Before that, at the first such scan: when one small correction of the
  // pose (at most scan_doubt_max_m and scan_doubt_max_deg) would make
  // those walls fit together, the pose's covariance was too small there (a
  // turn whose odometry is worse than its profile, a laser off the turning
  // axis that the log does not place): it grows by that correction squared
  // before the scan's walls are matched. Only while the turn is the
  // odometry's alone, as the right-angle doubt, and after a motion of at
  // most scan_doubt_max_step (a turn in place or a standstill: there a
  // profile's variances, which grow with the distance, have next to
  // nothing for a shift; while driving they cover some, and walls that all
  // refuse the pose then are rather a map's or an association's error,
  // left to the lost-track guard). 0: never.
  double scan_doubt_max_m = 0.15;
  double scan_doubt_max_deg = 4.0;
  double scan_doubt_max_step = 0.05;
  double diverged_position_sigma = 0.5;
  double diverged_heading_sigma_deg = 5.0;
  double prior_range = 45.0;         // m: walls sent in the prior
  double lost_sigma = 5.0;           // m: position sigma beyond which the pose is "lost"
  // Buildings are mostly rectangular: a new wall within this angle of
  // parallel or perpendicular to the map's first long wall is measured as
  // such once, with `right_angle_sigma_deg` (0: off). The axis wall is the
  // longest of the first three long walls square to each other. The correction goes
  // to the heading the wall was placed from, which a turn away from every
  // known wall would otherwise keep.
  double right_angle_tolerance_deg = 5.0;
  double right_angle_sigma_deg = 0.5;
  double right_angle_gate_chi2 = 10.8;  // 1 dof: a right angle further off than this is no right angle
  double right_angle_min_length = 3.0;  // m: walls shorter than this are neither axis nor squared
  // Walls seen but not (yet) in the map measure the heading against the
  // axes the same way, once per tracked line.
  bool right_angle_observations = true;
  // Lines that all say the heading is off by the same angle, and are all
  // refused by the gate, say that the heading's variance is too small: this
  // many of them (distinct lines, within right_angle_doubt_scans scans, all
  // on one side and within half the tolerance of each other) grow the
  // heading's variance by their mean innovation squared, and the last one
  // is measured again (0: never).
  int right_angle_doubt_count = 2;
  int right_angle_doubt_scans = 15;
  // A scan whose tilt is unknown (the motion's IMU is out) cannot tell a
  // wall from the ground seen on a slope: it updates walls already mapped
  // (the gate checks those) but adds none, unless this is true. Its lines
  // still measure the heading by right angles: after a turn in an outage
  // they are what brings the heading back.
  bool map_without_tilt = false;
  // A map wall that other walls are seen through (rays to an observed wall
  // cross it, well inside its ends, and end beyond it) in this many scans,
  // and in more scans than it was itself seen in since, is not there: a
  // vehicle that left, a fence, the crest of a slope (0: never judged).
  int bad_wall_scans = 5;
  // ... and over at least this share of its length, taken over those scans
  // (two walls in line mapped as one are seen through the gap between them
  // only: that is no reason to take both out).
  double see_through_share = 0.5;
  double see_through_margin = 0.5;  // m: inside the wall's ends, and beyond it
  double see_through_width = 2.0;   // m of the wall the rays must cross (wider than a door)
  // The laser plane is not level on rough ground, nor at the height a wall
  // was seen from once the robot has climbed: a ray that has risen more
  // than this (m) where it crosses the wall may pass over it, and a wall is
  // not judged from more than this above or below where it was last seen.
  double see_through_max_rise = 0.5;
  // An observation this close (both ends, m) to the line of a removed wall,
  // and along its extent, is not used: it is that wall again.
  double removed_wall_distance = 0.5;
  double landmark_gate_chi2 = 13.8;
  double landmark_range_floor = 0.01;   // m
  double landmark_bearing_floor_deg = 0.11;
};

struct MapWall {
  int id = -1;
  int p[2] = {-1, -1};      // point ids
  bool real[2] = {false, false};
  int observations = 0;
  int64_t created_utime = 0;
  double seen_height = 0;      // the robot's height (dead-reckoned) when it was last observed
  int seen_through = 0;        // scans in which other walls were seen through it
  int seen_since_through = 0;  // scans in which it was seen itself, since the first of those
  uint32_t through_bins = 0;   // which 32nds of its length were seen through
  bool bad = false;            // judged not there (see WallSlamOptions::bad_wall_scans)
  bool removed = false;        // taken out of the map without going back in time
};

// A map wall taken out of the map as it was when it was judged bad: later
// observations of it are not used, and map pictures draw it.
struct RemovedWall {
  int id = -1;
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();
  int64_t utime = 0;  // when it was judged bad
};

// What the association decided for each wall of a scan, so that one
// sequence can be replayed identically through another backend.
struct WallDecision {
  static constexpr int kSkip = -2;
  static constexpr int kNew = -1;
  int map_wall = kSkip;
  // A match held back while relocalising (kSkip): the wall fitted, and the
  // pose is not judged lost again for it.
  bool held = false;
  // A second piece of a wall another observation of this scan matched (the
  // two sides of a door): merged into that observation (its index).
  int fused_into = -1;
};
using DecisionLog = std::vector<std::vector<WallDecision>>;  // per scan

// One measurement update, for a trace of what the filter did.
struct UpdateRecord {
  int64_t utime = 0;
  char kind = 'w';        // 'w' wall line, 'e' endpoint bearing, 'l' landmark, 'n' new wall
  int feature = -1;       // map wall (or landmark point) id
  Eigen::VectorXd innovation;
  double nis = 0;         // normalised innovation squared
  bool accepted = false;
};
using UpdateTrace = std::function<void(const UpdateRecord&)>;

struct WallSlamStats {
  int64_t scans = 0, predictions = 0;
  int64_t wall_updates = 0, endpoint_updates = 0, walls_added = 0, corners_shared = 0;
  int64_t gate_rejections = 0, regate_rejections = 0, ambiguous = 0, joint_rejections = 0, unsupported_scans = 0,
          walls_held_back = 0, skipped = 0, extended_ends = 0, failed_updates = 0, relocalise_given_up = 0;
  int64_t landmark_updates = 0, landmarks_added = 0;
  // Normalised innovation squared of the accepted wall updates (2 dof; its
  // mean is 2 when the filter's covariances are right).
  double wall_nis_sum = 0;
  int64_t right_angle_updates = 0, right_angle_rejections = 0, right_angle_headings = 0, right_angle_doubts = 0;
  int64_t seen_through = 0, bad_walls = 0, removed_observations = 0;
  int64_t divergences = 0;
  int64_t scan_doubts = 0;  // scans whose walls together grew the pose's covariance (scan_doubt_max_m)
  int64_t fused_pieces = 0;  // observations merged into another of their scan (same wall)
};

class WallSlam {
 public:
  WallSlam(std::unique_ptr<FilterBackend> backend, WallSlamOptions options);

  void start(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov);
  void predict(const core::msgs::motion_t& motion);
  void observe_walls(const core::msgs::wall_observations_t& walls);
  void observe_landmarks(const core::msgs::landmark_observations_t& obs);
  void global_update() { backend_->global_update(); }
  // A copy of the whole state (the backend's estimate included).
  std::unique_ptr<WallSlam> clone() const { return std::make_unique<WallSlam>(*this); }

  // Walls judged bad and not handled yet, oldest first.
  std::vector<int> bad_walls() const;
  // Takes a wall out of the map where it is (its points stay in the
  // estimate, unobserved): the repair when going back is not possible.
  void remove_wall(int id);
  // The removed walls whose observations are not to be used (replaces the list).
  void set_removed(std::vector<RemovedWall> removed) { removed_ = std::move(removed); }
  const std::vector<RemovedWall>& removed() const { return removed_; }
  RemovedWall removal_of(int id) const;
  // Per observation of the last walls message: the map wall it updated or
  // started (-1: none).
  const std::vector<int>& last_outcome() const { return outcome_; }

  // Brings the walls near the robot up to date (compressed filter) and
  // lists them; call after predict().
  core::msgs::pose_prior_t prior_message(int64_t utime);
  core::msgs::pose_t pose_message(int64_t utime) const;
  core::msgs::map_t map_message(int64_t utime) const;

  // Keep what each scan did (the motion, the measurements applied), for
  // smoothed_poses() at the end of the run.
  void keep_pose_chain(bool keep) { keep_chain_ = keep; }
  // Every scan's pose re-estimated against the map as it is now
  // (trajectory_smoother.hpp), as pose messages; empty without the chain.
  std::vector<core::msgs::pose_t> smoothed_poses(const SmootherOptions& options, SmoothedTrajectory* summary);

  // Test hooks: record the associations, or replay recorded ones.
  void record_decisions(DecisionLog* log) { record_ = log; }
  void replay_decisions(const DecisionLog* log) { replay_ = log; }
  void trace_updates(UpdateTrace trace) { trace_ = std::move(trace); }
  const UpdateTrace& update_trace() const { return trace_; }

  FilterBackend& backend() { return *backend_; }
  const FilterBackend& backend() const { return *backend_; }
  const std::vector<MapWall>& walls() const { return walls_; }
  const WallSlamStats& stats() const { return stats_; }
  const WallSlamOptions& options() const { return options_; }
  bool lost() const;
  // m: sqrt of the position variance's trace.
  double position_sigma() const;
  // The pose is too uncertain to tell one wall from another (relocalise_sigma),
  // and relocalise_patience_s has not run out.
  bool relocalising() const;
  // This scan may add walls: its tilt is known, or map_without_tilt.
  bool may_map() const { return tilt_known_ || options_.map_without_tilt; }
  // The heading is a log's odometry alone (no gyro at all), not the
  // odometry bridging an IMU outage: only then may walls that agree against
  // it doubt it. In an outage the turns are corrected by the slip the gyro
  // showed and drift little, while the scans' tilt is unknown, so that the
  // lines are the suspect ones (the mock town route's 100 s outage, seed 10:
  // two lines 4 deg off square on the cross slope turned the heading by
  // 4.5 deg, ATE 0.06 -> 0.56 m).
  bool heading_from_odometry_alone() const { return odometry_heading_ && tilt_known_; }

 private:
  // The filter's pose, its covariance and the tilt into a pose or prior
  // message (both carry the same fields).
  template <class Message>
  void fill_pose(Message& m, int64_t utime) const {
    m.utime = utime;
    const Eigen::Vector3d pose = backend_->pose();
    const Eigen::Matrix3d cov = backend_->pose_cov();
    m.x = pose.x();
    m.y = pose.y();
    m.theta = pose.z();
    for (int i = 0; i < 9; ++i) m.cov[i] = cov(i / 3, i % 3);
    m.pitch = pitch_;
    m.roll = roll_;
  }

  // One wall of a scan, prepared for the filter.
  struct Observation {
    const core::msgs::wall_observation_t* msg = nullptr;
    SensorGeometry geometry;
    Eigen::Vector2d z;  // rho, alpha in the scan plane
    Eigen::Matrix2d r;  // their covariance
    Vec2 q[2];          // ends of the observed extent, scan plane
    Vec2 world[2];      // where those ends are, from the current pose
    // The ends' detections (wall_endpoints): whether each is a real end,
    // its bearing and that bearing's variance.
    bool end_real[2] = {false, false};
    double end_bearing[2] = {0, 0}, end_var[2] = {0, 0};
    // The map walls around it that it may be matched with (walls_near),
    // found once a scan by bring_up_candidates.
    std::vector<int> candidates;
  };
  Observation prepare(const core::msgs::wall_observation_t& w, const SensorGeometry& geometry) const;
  // How an observation fits a map wall: prediction, innovation, its
  // covariance and NIS (nullopt: no overlap, or implausibly far).
  struct WallFit {
    WallPrediction prediction;
    Eigen::Vector2d nu;
    Eigen::MatrixXd s;
    double nis = 0;
  };
  std::optional<WallFit> fit(const Observation& o, const MapWall& w);
  // Observations and the map walls they are matched with, together: the
  // innovations, their Jacobian (pose, then `points` two columns each), the
  // joint innovation covariance and each match's NIS alone.
  struct JointFit {
    std::vector<int> points;
    Eigen::VectorXd nu, nis;
    Eigen::MatrixXd h, s;
  };
  JointFit joint_fit(const std::vector<std::pair<const Observation*, int>>& matches);
  // Mahalanobis distance of an observation from a map wall (nullopt: no overlap).
  std::optional<double> distance(const Observation& o, const MapWall& w);
  bool plausible(const Eigen::Vector2d& innovation) const;
  // matched_by: per map wall, the observation of this scan that matched it (-1: none).
  WallDecision associate(const Observation& o, const std::vector<int>& matched_by);
  // Map walls whose cells meet the observation's surroundings.
  std::vector<int> walls_near(const Observation& o) const;
  // Each observation's candidates, and every map wall among them brought
  // up to date at once (distance() reads them exact, a wall at a time):
  // each level of the compressed filter's chain then grows once a scan,
  // not once a wall. Nothing for the EKF. Before associate().
  void bring_up_candidates(std::vector<Observation>& obs);
  // A wall matched earlier in this scan that the observation fits as well (-1: none).
  int taken_wall_fitted(const Observation& o, int proposed, const std::vector<int>& matched_by);
  // The pieces merged (WallDecision::fused_into) into the observations they join.
  void fuse_pieces(std::vector<Observation>& obs, const std::vector<WallDecision>& decisions);
  void check_joint_compatibility(const std::vector<Observation>& obs, std::vector<WallDecision>& decisions);
  void require_support(const std::vector<Observation>& obs, std::vector<WallDecision>& decisions);
  // Two of the scan's matches are walls at an angle (relocalise_min_angle_deg): they pin the pose.
  bool pinned_by(const std::vector<Observation>& obs, const std::vector<WallDecision>& decisions) const;
  // Counts the time spent relocalising; past relocalise_patience_s the guard
  // stands down until the pose is confident again.
  void track_relocalisation();
  // Normals (from the laser) of two walls at an angle, or on both sides: see diverged_scans.
  bool across(const std::vector<double>& normals) const;
  // The scan's proposed map walls all refuse the pose by one small
  // correction: the pose's covariance grows by it (scan_doubt_max_m).
  void doubt_pose_refused_by_scan(const std::vector<Observation>& obs);
  // Counts the scans whose proposed map walls all failed; see diverged_scans.
  void track_consistency(const core::msgs::wall_observations_t& scan, const std::vector<char>& dropped,
                         const std::vector<WallDecision>& decisions, int64_t updates_before);
  void update_wall(MapWall& w, const Observation& o);
  void update_endpoints(MapWall& w, const Observation& o);
  void extend_ends(MapWall& w, const Observation& o);
  int add_wall(const Observation& o, const std::vector<Observation>& all, const std::vector<WallDecision>& decisions,
               const std::vector<int>& created);
  void rebin(const MapWall& w);
  // The right-angle measurement of a new wall against the axis wall.
  void square_up(const MapWall& w);
  void choose_axis();
  void square_observation(const Observation& o);
  // A line square to the axes: across them or along, and where (m along
  // the normal of that family): two tracks of one wall are one line.
  struct SquareLine {
    bool across = false;
    double offset = 0;
  };
  static constexpr double kSameLineOffset = 1.0;  // m
  static SquareLine square_line(double angle, double axis_angle, const Vec2& point);
  // A refused right-angle heading measurement of `line`; true when it and
  // the refused ones before it agree enough to doubt the heading, whose
  // variance has then grown.
  bool doubt_heading(const SquareLine& line, double innovation);
  // The pose's covariance grown by these sigmas (m, rad), as by a zero motion.
  void grow_pose_doubt(double position_sigma, double heading_sigma);
  double wall_length(const MapWall& w) const;
  double off_square(const MapWall& a, const MapWall& b) const;
  void remember_landmark(int point);
  SmootherMap smoother_map();
  // Observations on the line of a removed wall are dropped (kSkip).
  void drop_removed(const std::vector<Observation>& obs, std::vector<WallDecision>& decisions);
  bool on_removed_line(const Observation& o) const;
  // Counts, per map wall, the scans in which other walls were seen through it.
  void judge_seen_through(const std::vector<Observation>& obs);
  // Rays from `sensor` to the points `beyond` (world), which are `rise` (m)
  // above the laser's height each (the tilted scan plane).
  // Which 32nds of the wall the rays crossed (0: not seen through).
  uint32_t seen_through(const MapWall& w, const Vec2& sensor, const std::vector<Vec2>& beyond,
                        const std::vector<double>& rise) const;
  double through_share(const MapWall& w) const;

  BackendCopy backend_;
  WallSlamOptions options_;
  double alpha_floor_, landmark_bearing_floor_, max_innovation_angle_;  // rad, from the options' degrees
  std::vector<MapWall> walls_;
  std::unordered_map<int, std::vector<int>> point_walls_;  // point id -> walls using it
  std::unordered_map<int, int> landmarks_;                 // sensor landmark id -> point id
  std::vector<int> landmark_points_;
  std::vector<Vec2> landmark_seen_at_;  // where each was last observed (chooses candidates)
  WallGrid grid_;
  int axis_wall_ = -1;  // the first long wall: the building's axes
  std::unordered_set<int> squared_tracks_;  // tracked lines that measured the heading
  struct RefusedHeading {
    int64_t scan;
    SquareLine line;
    double innovation;  // rad
  };
  std::vector<RefusedHeading> refused_headings_;  // recent, for doubt_heading
  WallSlamStats stats_;
  double pitch_ = 0, roll_ = 0;
  bool tilt_known_ = true;  // the last motion's pitch and roll were measured
  double last_step_ = 0;           // m: how far the last motion went
  bool odometry_heading_ = false;  // the last motion's turn is the odometry's alone (no gyro)
  double height_ = 0;  // m: the robot's height, dead-reckoned from the motions and the pitch
  bool keep_chain_ = false;
  PoseChainLog chain_;
  DecisionLog* record_ = nullptr;
  const DecisionLog* replay_ = nullptr;
  UpdateTrace trace_;
  int64_t utime_ = 0;  // of the scan being processed
  int64_t relocalising_since_ = -1;  // utime, or -1 while the pose is confident
  bool relocalise_given_up_ = false;
  std::vector<RemovedWall> removed_;
  std::vector<int> bad_;  // walls judged bad, in the order judged (removed ones too)
  std::vector<int> outcome_;
  int inconsistent_scans_ = 0;  // in a row
  int divergence_streak_ = 0;   // divergences since the last update
  // Since a divergence, until two walls at an angle pin the pose again:
  // relocalising, whatever the pose's sigma.
  bool recovering_ = false;
  void trace(char kind, int feature, const Eigen::VectorXd& nu, const Eigen::MatrixXd& s, bool accepted) const;
};

}  // namespace wallslam::filters
