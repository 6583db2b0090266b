// carmen_player: plays a CARMEN or DP-SLAM log onto the bus, read and
// repaired exactly as `wallslam import-carmen` would (see README.md).

#include <cmath>

#include "carmen_import.hpp"
#include "carmen_laser_mount.hpp"
#include "laser_mount.hpp"
#include "wallslam/param_table.hpp"
#include "wallslam/registry.hpp"

namespace wallslam::sources {

using namespace core;

struct CarmenPlayerOptions {
  std::string file;
  double laser_height = 0.4;     // m
  std::string odometry_noise = "none";
  int noise_seed = 1;
  double rate = 0;               // scans/s; 0: the log's times
  double max_range = 0;          // m; 0: the log's, and saturation found from the data
  std::string laser_mount;       // "X,Y,YAW_DEG"; empty: the log's
};

const ParamTable<CarmenPlayerOptions>& carmen_player_params() {
  using O = CarmenPlayerOptions;
  static const auto table =
      ParamTable<O>()
          .path("file", &O::file, "CARMEN log (.log or .log.gz; DP-SLAM's text format too)")
          .add("laser_height", &O::laser_height, "m", "Height of the laser above the ground (logs never say)")
          .range(0, 10)
          .add("odometry_noise", &O::odometry_noise, "",
               "none, standard, or d=..,l=..,theta=..,theta_per_m=.. (as import-carmen --odometry-noise)")
          .check([](const std::string& spec) { carmen::parse_odometry_noise(spec); })
          .add("noise_seed", &O::noise_seed, "", "Seed of the odometry noise (as import-carmen --seed)")
          .range(0, 4294967295)
          .add("rate", &O::rate, "Hz", "If > 0: times from record order at this many scans per second")
          .range(0, 1e4)
          .add("max_range", &O::max_range, "m", "If > 0: the max range of every laser, over what the log says")
          .range(0, 1000)
          .add("laser_mount", &O::laser_mount, "",
               "X,Y,YAW_DEG: the front laser's place on the robot (m forward, m left, degrees), over what the log "
               "says (as import-carmen --laser-mount; empty: the log's)")
          .check([](const std::string& spec) {
            carmen::CarmenReadOptions unused;
            carmen::apply_laser_mount(spec, unused, "laser_mount");
          });
  return table;
}

class CarmenPlayer : public SourceNode {
 public:
  static PluginSpec spec() {
    PluginSpec s("carmen_player", PluginKind::Source,
                 "Plays a CARMEN log (ODOM, FLASER, RLASER, RAWLASER1-4, ROBOTLASER1) or a DP-SLAM log: scans, "
                 "odometry and the scans' reference poses, times repaired as import-carmen does");
    carmen_player_params().declare(s);
    s.publishes_port<msgs::laser_scan_t>("scan", "Laser scans");
    s.publishes_port<msgs::odometry_t>("odometry", "Odometry (perturbed when odometry_noise is set)");
    s.publishes_port<msgs::ground_truth_t>("ground_truth", "The scans' reference poses (corrected logs)");
    return s;
  }

  explicit CarmenPlayer(NodeContext& ctx)
      : ctx_(ctx),
        timeline_(carmen::import_log(require_file(ctx.params()), settings(carmen_player_params().read(ctx.params())))),
        scan_(ctx.publisher<msgs::laser_scan_t>("scan")),
        odometry_(ctx.publisher<msgs::odometry_t>("odometry")),
        truth_(ctx.publisher<msgs::ground_truth_t>("ground_truth")) {
    // Where the laser sits, if the log does not say and the user did not.
    if (ctx.params().get_string("laser_mount").empty()) mount_ = filters::place_unstated_laser(timeline_);
  }

  std::optional<int64_t> next_utime() override {
    if (next_ >= timeline_.events.size()) return std::nullopt;
    return timeline_.events[next_].utime;
  }

  void step() override {
    const carmen::Event& e = timeline_.events[next_++];
    if (const auto* odo = std::get_if<msgs::odometry_t>(&e.message)) {
      msgs::odometry_t o = *odo;
      o.seq = odometry_count_++;
      odometry_.publish(o);
      return;
    }
    msgs::laser_scan_t s = std::get<msgs::laser_scan_t>(e.message);
    s.seq = scans_++;
    if (e.reference_pose) publish_reference(e.utime, *e.reference_pose);
    scan_.publish(s);
  }

  std::optional<double> fraction_done() const override {
    if (timeline_.events.empty()) return 1.0;
    return static_cast<double>(next_) / static_cast<double>(timeline_.events.size());
  }

  void finish() override {
    const carmen::RepairReport& r = timeline_.report;
    auto& m = ctx_.metrics();
    m.count("records", r.records);
    m.count("scans", scans_);
    m.count("odometry", odometry_count_);
    m.count("repaired_times", r.zero_times + r.missing_times + r.rounded_times + r.duplicated_times +
                                  r.backwards_times + r.outlier_times);
    m.count("saturated_ranges", r.saturated_ranges);
    if (mount_.scans > 0) {
      m.count("laser_mount_turns", mount_.estimate.used);
      m.set("laser_mount_x_m", mount_.applied ? mount_.estimate.offset.x() : 0.0);
      m.set("laser_mount_y_m", mount_.applied ? mount_.estimate.offset.y() : 0.0);
    }
    if (r.truncated) m.fault("truncated_log", r.truncation + " (the records before it were played)");
  }

 private:
  static const std::string& require_file(const Params& p) {
    const std::string& file = p.get_string("file");
    if (file.empty()) throw InputError(SourceLocation("carmen_player"), "parameter 'file' is required");
    return file;
  }

  static carmen::ImportSettings settings(const CarmenPlayerOptions& o) {
    carmen::ImportSettings s;
    s.read.laser_height = o.laser_height;
    carmen::apply_laser_mount(o.laser_mount, s.read, "carmen_player laser_mount");
    if (o.max_range > 0) s.read.max_range = o.max_range;
    if (o.rate > 0) s.timing.rate_hz = o.rate;
    s.noise = carmen::parse_odometry_noise(o.odometry_noise);
    s.seed = static_cast<uint64_t>(o.noise_seed);
    return s;
  }

  void publish_reference(int64_t utime, const carmen::PlanarPose& p) const {
    msgs::ground_truth_t g{};
    g.utime = utime;
    g.x = p.x;
    g.y = p.y;
    g.yaw = p.theta;
    truth_.publish(g);
  }

  NodeContext& ctx_;
  carmen::Timeline timeline_;
  filters::UnstatedMount mount_;
  Publisher<msgs::laser_scan_t> scan_;
  Publisher<msgs::odometry_t> odometry_;
  Publisher<msgs::ground_truth_t> truth_;
  std::size_t next_ = 0;
  int32_t scans_ = 0, odometry_count_ = 0;
};

}  // namespace wallslam::sources

WALLSLAM_PLUGIN(wallslam::sources::CarmenPlayer)
