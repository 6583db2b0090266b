#pragma once
// Walls in one scan, found in the paper's order (§III):
//  1. tracked walls: the lines of the previous scan moved by the predicted
//     motion, each searched only in its window of beams and line parameters;
//  2. map walls: an imaginary scan of the filter's map from the prior pose
//     gives the walls that should be visible, with their beam window;
//  3. one new wall: the single strongest line of a range-weighted Hough
//     transform over the points left.
// Points given to a wall are removed before the next search. A new wall must
// pass the tests (continuous length, residual, point density) to be tracked,
// and is offered to the filter once it has been tracked over a few scans
// while the robot moved and stayed put in the world: a line that moves with
// the robot (the ground seen on a slope) never qualifies.

#include <optional>
#include <vector>

#include "hough.hpp"
#include "wallslam/geometry/angles.hpp"
#include "segments.hpp"
#include "wallslam/geometry/pose2.hpp"

namespace wallslam::features {

// The defaults are the hough_walls plugin's (its angles in degrees).
struct ExtractorOptions {
  HoughOptions hough;
  SegmentOptions segment;
  // New walls
  bool new_walls = true;
  int new_wall_attempts = 2;     // strongest lines tried per scan until one passes
  double min_length = 1.0;       // m, continuous
  int min_points = 6;
  double max_residual = 0.05;    // m
  double min_fill = 0.7;         // inliers per beam spanned (see-through fences fail)
  double min_range = 0.3;        // m: closer points are the robot itself or noise
  // Ground hits: a new wall whose points lie at or below the level of the
  // ground under the robot (laser height minus this margin) is the ground.
  double ground_margin = 0.08;   // m
  // Two walls of one scan on the same line (within these) are one wall seen
  // in two pieces, if what lies between them is in front of the line.
  double merge_rho = 0.15;       // m
  double merge_alpha = 0.05;     // rad
  // Confirmation of new walls
  int confirm_scans = 4;         // sightings at least...
  double confirm_motion = 0.2;   // ...over which the robot travelled this (or turned 0.1 rad)
  int confirm_window = 12;       // sightings remembered for the test
  double confirm_rho = 0.10;     // m, spread of the world-frame line over the track
  double confirm_rho_per_m = 0.03;  // m per m travelled over the track, on top
  double confirm_alpha = geometry::deg2rad(3.0);  // rad
  // Searches for known walls
  double track_rho_window = 0.3;   // m
  double track_alpha_window = geometry::deg2rad(4.0);  // rad
  double map_rho_window = 0.4;     // m (plus the prior's uncertainty)
  double map_alpha_window = geometry::deg2rad(5.0);    // rad
  int window_margin = 4;           // beams beyond the expected extent
  double min_observed_length = 0.5;// m
  int min_observed_points = 4;
  double max_observed_residual = 0.04;  // m
  int max_missed = 2;              // scans a track survives unseen
};

struct PriorWall {
  int id = -1;
  Vec2 p0{0, 0}, p1{0, 0};  // world frame
};

struct Prior {
  geometry::Pose2 pose;                              // robot, world frame
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  std::vector<PriorWall> walls;
};

enum class Origin { Tracked = 0, Map = 1, New = 2 };

struct WallFeature {
  WallSegment segment;
  Origin origin = Origin::New;
  int track_id = -1;
  int map_id = -1;          // map wall it is, or -1
  bool new_wall = false;    // confirmed: the filter may add it
};

class WallExtractor {
 public:
  explicit WallExtractor(ExtractorOptions options = {});

  // `motion`: robot motion since the previous scan (in the robot frame then);
  // `laser_offset`: horizontal offset of the laser from the robot origin at
  // this scan's tilt (geometry::mount_horizontal_offset).
  std::vector<WallFeature> extract(const ScanPoints& scan, const geometry::Pose2& motion,
                                   const Vec2& laser_offset, const Prior* prior);

  const ExtractorOptions& options() const { return options_; }
  int tracks() const { return static_cast<int>(tracks_.size()); }

 private:
  struct Track {
    explicit Track(int id_) : id(id_) {}
    int id;
    int map_id = -1;
    Line line;               // in the horizontal frame of the last scan
    int first_beam = 0, last_beam = 0;
    int seen = 0, missed = 0;
    // The last confirm_window sightings: the line in the extractor's
    // odometry frame and where the robot was.
    std::vector<Line> world;
    std::vector<geometry::Pose2> from;
    std::vector<char> passed;  // whether each sighting passed the new-wall tests
  };
  struct Expected {
    int map_id;
    Line line;
    int first_beam, last_beam;
  };

  std::optional<WallFeature> search_near(const ScanPoints& scan, const Line& expected, int first_beam,
                                         int last_beam, double rho_window, double alpha_window);
  std::vector<Expected> imaginary_scan(const ScanPoints& scan, const Vec2& laser_offset, const Prior& prior) const;
  void take(const WallSegment& s);
  void merge_duplicates(const ScanPoints& scan, std::vector<WallFeature>& found, std::vector<std::size_t>& track_of,
                        std::vector<Track>& next) const;
  bool passes_new_wall_tests(const ScanPoints& scan, const WallSegment& s) const;
  bool stable_in_world(const Track& t) const;

  ExtractorOptions options_;
  RangeWeightedHough hough_;
  std::vector<Track> tracks_;
  std::vector<char> taken_;
  std::vector<int> available_;
  geometry::Pose2 odometry_;  // own dead reckoning, for the confirmation test
  Vec2 last_offset_{0, 0};
  int next_track_ = 0;
  bool first_ = true;
};

// A line seen from another frame: `pose` is the frame the line is in,
// expressed in the target frame.
Line transform_line(const Line& l, const geometry::Pose2& pose);

}  // namespace wallslam::features
