// wall_endpoints: real wall endpoints (corners, free ends) in each scan
// (see README.md).

#include <deque>

#include "endpoint_detector.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::features {

using namespace core;

class WallEndpoints : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s("wall_endpoints", PluginKind::Feature,
                 "Decides which wall ends are real (corners, free ends with a depth jump) and gives their bearings");
    s.param("depth_jump", 0.5, "m", "A beam past the end this much behind the wall's line makes it a free end").range(0.01, 100);
    s.param("corner_distance", 0.4, "m", "Two walls' ends this close to their lines' intersection make a corner").range(0.01, 100);
    s.param("corner_min_angle_deg", 30.0, "deg", "Smallest angle between two walls at a corner").range(1, 90);
    s.param("max_incidence_deg", 75.0, "deg", "Ends seen more obliquely than this are not trusted").range(10, 90);
    s.param("max_range_fraction", 0.9, "", "Ends beyond this fraction of the laser's range are not trusted").range(0.1, 1);
    s.param("skip_invalid", 2, "beams", "Invalid beams skipped past an end").range(0, 1000);
    s.param("bearing_noise_deg", 0.15, "deg", "1-sigma floor of an end's bearing").range(0, 45);
    s.param("max_end_height", 2.0, "m",
            "Free ends are trusted only where the beam meets the wall between the robot's ground and this height above the laser")
        .range(0, 100);
    s.subscribes_port<msgs::laser_scan_t>("scan", "Laser scans");
    s.subscribes_port<msgs::wall_observations_t>("walls_in", "Walls found in each scan");
    s.publishes_port<msgs::wall_observations_t>("walls", "The same walls with their endpoints");
    return s;
  }

  explicit WallEndpoints(NodeContext& ctx) : ctx_(ctx), pub_(ctx.publisher<msgs::wall_observations_t>("walls")) {
    const Params& p = ctx.params();
    options_.depth_jump = p.get_double("depth_jump");
    options_.corner_distance = p.get_double("corner_distance");
    options_.corner_min_angle = geometry::deg2rad(p.get_double("corner_min_angle_deg"));
    options_.max_incidence = geometry::deg2rad(p.get_double("max_incidence_deg"));
    options_.max_range_fraction = p.get_double("max_range_fraction");
    options_.skip_invalid = static_cast<int>(p.get_int("skip_invalid"));
    options_.bearing_noise = geometry::deg2rad(p.get_double("bearing_noise_deg"));
    options_.max_end_height = p.get_double("max_end_height");
    ctx.subscribe<msgs::laser_scan_t>("scan", [this](const msgs::laser_scan_t& s) {
      scans_.push_back(s);
      while (scans_.size() > 64) scans_.pop_front();  // walls that never came
    });
    ctx.subscribe<msgs::wall_observations_t>("walls_in", [this](const msgs::wall_observations_t& w) { on_walls(w); });
  }

  void finish() override {
    auto& m = ctx_.metrics();
    m.count("corners", stats_.corners);
    m.count("free_ends", stats_.free_ends);
    m.count("open_ends", stats_.open_ends);
  }

 private:
  void on_walls(msgs::wall_observations_t w) {
    while (!scans_.empty() && scans_.front().utime < w.utime) scans_.pop_front();
    if (!scans_.empty() && scans_.front().utime == w.utime && w.nwalls > 0) {
      const ScanPoints points = ScanPoints::from_scan(scans_.front(), w.pitch, w.roll);
      const EndpointStats s = detect_endpoints(points, w.walls, options_);
      stats_.corners += s.corners;
      stats_.free_ends += s.free_ends;
      stats_.open_ends += s.open_ends;
    } else if (w.nwalls > 0) {
      ctx_.metrics().dropped("scan_missing", "walls_in", "no scan for the walls at " + std::to_string(w.utime) +
                                               " us; ends left open");
    }
    pub_.publish(w);
  }

  NodeContext& ctx_;
  Publisher<msgs::wall_observations_t> pub_;
  EndpointOptions options_;
  EndpointStats stats_;
  std::deque<msgs::laser_scan_t> scans_;
};

}  // namespace wallslam::features

WALLSLAM_PLUGIN(wallslam::features::WallEndpoints)
