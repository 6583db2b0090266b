// hough_walls: building walls in laser scans by a range-weighted Hough
// transform (see README.md).

#include <deque>
#include <map>

#include "wall_extractor.hpp"
#include "wall_messages.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/geometry/tilt.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::features {

using namespace core;

class HoughWalls : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("hough_walls", PluginKind::Feature,
                 "Walls in laser scans: tracked walls, map walls from the prior, and one new wall per scan "
                 "from a range-weighted Hough transform, on tilt-corrected points");
    s.param("coarse_alpha_deg", 8.0, "deg", "Coarse Hough angle step").range(1, 30);
    s.param("coarse_rho_bins", 32, "", "Coarse Hough distance bins").range(4, 1024);
    s.param("fine_alpha_deg", 1.0, "deg", "Fine Hough angle step").range(0.05, 5);
    s.param("fine_rho_bins", 256, "", "Fine Hough distance bins over rho_max").range(16, 8192);
    s.param("rho_max", 40.0, "m", "Largest wall distance searched").range(1, 1000);
    s.param("inlier_distance", 0.10, "m", "Points this close to a Hough line belong to it").range(0.005, 10);
    s.param("max_gap", 0.30, "m", "Longest gap inside a continuous wall").range(0.01, 100);
    s.param("noise_floor", 0.01, "m", "Per-point noise assumed in the line covariances").range(1e-4, 10);
    s.param("new_walls", true, "", "Look for a new wall in each scan");
    s.param("new_wall_attempts", 2, "", "Strongest lines tried per scan until one passes the new-wall tests").range(1, 100);
    s.param("min_length", 1.0, "m", "New walls: shortest continuous length").range(0, 1000);
    s.param("min_points", 6, "", "New walls: fewest points").range(2, 100000);
    s.param("max_residual", 0.05, "m", "New walls: largest spread of the points about the line").range(0, 10);
    s.param("min_fill", 0.7, "", "New walls: points per beam spanned (density; see-through fences fail)").range(0, 1);
    s.param("min_range", 0.3, "m", "Ignore closer points").range(0, 1000);
    s.param("confirm_scans", 4, "", "Scans a new wall is tracked before the filter may add it").range(1, 1000);
    s.param("confirm_motion", 0.2, "m", "Travel needed while it is tracked").range(0, 1000);
    s.param("confirm_rho", 0.10, "m", "Largest drift of its world-frame distance over those scans").range(0, 100);
    s.param("confirm_rho_per_m", 0.03, "m/m",
            "Drift allowed on top of confirm_rho per metre travelled meanwhile (odometry error; the ground "
            "seen on a slope drifts by a good fraction of the travel)").range(0, 10);
    s.param("confirm_alpha_deg", 3.0, "deg", "Largest drift of its world-frame angle").range(0, 180);
    s.param("track_rho_window", 0.3, "m", "Tracked walls: search window in distance").range(0.01, 100);
    s.param("track_alpha_window_deg", 4.0, "deg", "Tracked walls: search window in angle").range(0.1, 90);
    s.param("map_rho_window", 0.4, "m", "Map walls: search window in distance (plus 3 sigma of the prior)").range(0.01, 100);
    s.param("map_alpha_window_deg", 5.0, "deg", "Map walls: search window in angle (plus 3 sigma)").range(0.1, 90);
    s.param("window_margin", 4, "beams", "Beams searched beyond a wall's expected extent").range(0, 100000);
    s.param("min_observed_length", 0.5, "m", "Known walls: shortest observation reported").range(0, 1000);
    s.param("min_observed_points", 4, "", "Known walls: fewest points").range(2, 100000);
    s.param("max_observed_residual", 0.04, "m", "Known walls: largest spread of the points about the line").range(0, 10);
    s.param("max_missed", 2, "scans", "A track survives this many scans unseen").range(0, 1000);
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans");
    s.subscribes_port<msgs::motion_t>("motion", "Dead-reckoned motion and tilt at each scan");
    s.subscribes_port<msgs::pose_prior_t>("prior", "The filter's prior: predicted pose and nearby map walls", false);
    s.publishes_port<msgs::wall_observations_t>("walls", "The walls found in each scan");
    return s;
  }

  explicit HoughWalls(NodeContext& ctx) : ctx_(ctx), pub_(ctx.publisher<msgs::wall_observations_t>("walls")) {
    const Params& p = ctx.params();
    ExtractorOptions o;
    o.hough.coarse_alpha = geometry::deg2rad(p.get_double("coarse_alpha_deg"));
    o.hough.coarse_rho_bins = static_cast<int>(p.get_int("coarse_rho_bins"));
    o.hough.fine_alpha = geometry::deg2rad(p.get_double("fine_alpha_deg"));
    o.hough.fine_rho_bins = static_cast<int>(p.get_int("fine_rho_bins"));
    o.hough.rho_max = p.get_double("rho_max");
    o.segment.inlier_distance = p.get_double("inlier_distance");
    o.segment.max_gap = p.get_double("max_gap");
    o.segment.noise_floor = p.get_double("noise_floor");
    o.new_walls = p.get_bool("new_walls");
    o.new_wall_attempts = static_cast<int>(p.get_int("new_wall_attempts"));
    o.min_length = p.get_double("min_length");
    o.min_points = static_cast<int>(p.get_int("min_points"));
    o.max_residual = p.get_double("max_residual");
    o.min_fill = p.get_double("min_fill");
    o.min_range = p.get_double("min_range");
    o.confirm_scans = static_cast<int>(p.get_int("confirm_scans"));
    o.confirm_motion = p.get_double("confirm_motion");
    o.confirm_rho = p.get_double("confirm_rho");
    o.confirm_rho_per_m = p.get_double("confirm_rho_per_m");
    o.confirm_alpha = geometry::deg2rad(p.get_double("confirm_alpha_deg"));
    o.track_rho_window = p.get_double("track_rho_window");
    o.track_alpha_window = geometry::deg2rad(p.get_double("track_alpha_window_deg"));
    o.map_rho_window = p.get_double("map_rho_window");
    o.map_alpha_window = geometry::deg2rad(p.get_double("map_alpha_window_deg"));
    o.window_margin = static_cast<int>(p.get_int("window_margin"));
    o.min_observed_length = p.get_double("min_observed_length");
    o.min_observed_points = static_cast<int>(p.get_int("min_observed_points"));
    o.max_observed_residual = p.get_double("max_observed_residual");
    o.max_missed = static_cast<int>(p.get_int("max_missed"));
    options_ = o;
    extractor_ = std::make_unique<WallExtractor>(o);
    use_prior_ = ctx.subscribes("prior");

    ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& s) { scans_.push_back(s); });
    ctx.subscribe<msgs::motion_t>("motion", [this](const msgs::motion_t& m) { on_motion(m); });
    ctx.subscribe<msgs::pose_prior_t>("prior", [this](const msgs::pose_prior_t& p) { on_prior(p); });
  }

  void finish() override {
    // A run that never saw a wall: whatever uses these walls is dead reckoning.
    if (walls_ == 0 && processed_ >= kLongStretch) ctx_.metrics().failed(no_walls_reason(last_laser_height_));
    // Motions still waiting for a prior that will not come.
    while (!motions_.empty()) {
      process(motions_.begin()->second, nullptr);
      motions_.erase(motions_.begin());
    }
    auto& m = ctx_.metrics();
    m.count("scans", processed_);
    m.count("walls", walls_);
    m.count("new_walls_offered", offered_);
  }

 private:
  void on_motion(const msgs::motion_t& m) {
    if (!use_prior_) {
      process(m, nullptr);
      return;
    }
    motions_[m.utime] = m;
    // A newer motion means the priors of older ones are not coming.
    while (motions_.size() > 1 && motions_.begin()->first < m.utime - 1000000) {
      process(motions_.begin()->second, nullptr);
      motions_.erase(motions_.begin());
    }
  }

  void on_prior(const msgs::pose_prior_t& p) {
    auto it = motions_.find(p.utime);
    if (it == motions_.end()) return;  // a prior for a scan we do not have
    // Older motions without a prior go first, in order.
    while (motions_.begin() != it) {
      process(motions_.begin()->second, nullptr);
      motions_.erase(motions_.begin());
    }
    Prior prior;
    prior.pose = {p.x, p.y, p.theta};
    for (int i = 0; i < 9; ++i) prior.cov(i / 3, i % 3) = p.cov[i];
    for (int i = 0; i < p.nwalls; ++i) prior.walls.push_back({p.wall_id[i], {p.x0[i], p.y0[i]}, {p.x1[i], p.y1[i]}});
    process(it->second, &prior);
    motions_.erase(it);
  }

  void process(const msgs::motion_t& m, const Prior* prior) {
    // The scan of this motion; older scans without a motion are dropped.
    while (!scans_.empty() && scans_.front().utime < m.utime) scans_.pop_front();
    if (scans_.empty() || scans_.front().utime != m.utime) return;
    const msgs::laser_scan_t scan = std::move(scans_.front());
    scans_.pop_front();
    ++processed_;
    msgs::wall_observations_t out{};
    out.utime = scan.utime;
    out.scan_seq = scan.seq;
    out.pitch = m.pitch;
    out.roll = m.roll;
    for (int i = 0; i < 6; ++i) out.sensor_pose[i] = scan.sensor_pose[i];
    if (check_scan(scan)) {
      const ScanPoints points = ScanPoints::from_scan(scan, m.pitch, m.roll);
      if (points.valid_count == 0)
        ctx_.metrics().dropped("empty_scan", "scan", "scan " + std::to_string(scan.seq) + " has no valid beam");
      else if (points.invalid_count > 0)
        ctx_.metrics().count("invalid_beams", points.invalid_count);
      const Vec2 offset = geometry::mount_horizontal_offset(
          {scan.sensor_pose[0], scan.sensor_pose[1], scan.sensor_pose[2]}, m.pitch, m.roll);
      const geometry::Pose2 motion = (m.flags & msgs::motion_t::FLAG_FIRST) ? geometry::Pose2{}
                                                                            : geometry::Pose2{m.dx, m.dy, m.dtheta};
      for (const WallFeature& f : extractor_->extract(points, motion, offset, prior)) {
        out.walls.push_back(to_message(f));
        offered_ += f.new_wall;
      }
      watch_for_walls(points, static_cast<int>(out.walls.size()));
      last_laser_height_ = points.laser_height;
    }
    out.nwalls = static_cast<int32_t>(out.walls.size());
    walls_ += out.nwalls;
    pub_.publish(out);
  }

  // False for scans that cannot be used; a change of beam count restarts
  // the tracking (beam indices no longer mean the same).
  bool check_scan(const msgs::laser_scan_t& scan) {
    if (scan.nranges == 0) {
      ctx_.metrics().dropped("zero_beams", "scan", "scan " + std::to_string(scan.seq) + " has no beams");
      return false;
    }
    if (!(scan.angle_increment > 0) || !std::isfinite(scan.angle_min)) {
      ctx_.metrics().dropped("bad_scan_geometry", "scan", "scan " + std::to_string(scan.seq) + " has no usable angles");
      return false;
    }
    if (beams_ && scan.nranges != beams_) {
      ctx_.metrics().fault("beam_count_changed", "scan " + std::to_string(scan.seq) + " has " +
                                                     std::to_string(scan.nranges) + " beams, earlier scans " +
                                                     std::to_string(beams_) + "; tracking restarts");
      extractor_ = std::make_unique<WallExtractor>(options_);
    }
    beams_ = scan.nranges;
    return true;
  }

  NodeContext& ctx_;
  Publisher<msgs::wall_observations_t> pub_;
  ExtractorOptions options_;
  std::unique_ptr<WallExtractor> extractor_;
  bool use_prior_ = false;
  std::deque<msgs::laser_scan_t> scans_;
  std::map<int64_t, msgs::motion_t> motions_;
  int beams_ = 0;
  // Scans in a row without a wall, and how many of their returns lay at
  // the ground under the laser: why a long stretch without walls happened.
  struct WalllessStretch {
    int64_t scans = 0, points = 0, ground = 0;
    bool reported = false;
  };
  static constexpr int64_t kLongStretch = 50;  // scans

  void watch_for_walls(const ScanPoints& points, int walls) {
    if (walls > 0) {
      stretch_ = {};
      return;
    }
    const double ground = -(points.laser_height - extractor_->options().ground_margin);
    for (const ScanPoint& p : points.beams)
      if (p.valid) {
        ++stretch_.points;
        stretch_.ground += p.height < ground;
      }
    if (++stretch_.scans >= kLongStretch && !stretch_.reported) {
      stretch_.reported = true;
      ctx_.metrics().fault("no_walls", no_walls_reason(points.laser_height));
    }
  }

  std::string no_walls_reason(double laser_height) const {
    char text[300];
    const double share = stretch_.points > 0 ? static_cast<double>(stretch_.ground) / stretch_.points : 0;
    if (share >= 0.8)
      std::snprintf(text, sizeof text,
                    "laser height %.2f m: every line is taken for ground (%.0f %% of the returns of %lld scans lie "
                    "at or below the ground under the laser); give the laser's mounting height (the robot profile, "
                    "or import-carmen --laser-height)",
                    laser_height, 100 * share, static_cast<long long>(stretch_.scans));
    else
      std::snprintf(text, sizeof text,
                    "no wall in %lld scans in a row: no line in them passed the new-wall tests (length, points, "
                    "straightness, density)",
                    static_cast<long long>(stretch_.scans));
    return text;
  }

  WalllessStretch stretch_;
  double last_laser_height_ = 0;
  int64_t processed_ = 0, walls_ = 0, offered_ = 0;
};

}  // namespace wallslam::features

WALLSLAM_PLUGIN(wallslam::features::HoughWalls)
