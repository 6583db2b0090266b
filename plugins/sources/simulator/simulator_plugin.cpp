// simulator: the simulated outdoor site as a source (see README.md).

#include <algorithm>
#include <memory>

#include "route.hpp"
#include "simulation.hpp"
#include "stamp_regulariser.hpp"
#include "wallslam/clock.hpp"
#include "wallslam/registry.hpp"
#include "world_render.hpp"

namespace wallslam::sources {

using namespace core;

class Simulator : public SourceNode {
 public:
  static PluginSpec spec() {
    PluginSpec s("simulator", PluginKind::Source,
                 "Simulated outdoor site: skid-steer robot on terrain with odometry, IMU, tilted laser, "
                 "sonar and ground truth; follows a route or velocity commands");
    s.path("world", "", "World file (share/worlds/*.yaml)");
    s.path("route", "", "Route to follow (share/worlds/*_route.yaml); empty: drive by cmd_vel");
    s.param("duration", 0.0, "s", "Stop after this much simulated time (0: when the route or the explorer ends)").range(0, 1e7);
    s.param("world_png", "", "", "If set, write a top-down picture of the world (and route) to this file in the output folder");
    s.param("cmd_timeout", 0.5, "s", "Stop the base when no velocity command came for this long").range(0.01, 3600);
    s.param("laser_dropout", 0.0, "", "Fault: probability a scan is lost").range(0, 1);
    s.param("laser_nan", 0.0, "", "Fault: probability a beam reads NaN").range(0, 1);
    s.param("laser_inf", 0.0, "", "Fault: probability a beam reads +inf").range(0, 1);
    s.param("imu_outages", std::vector<double>{}, "s", "Fault: IMU silent over [t0, t1, t0, t1, ...] (sim time)")
        .range(0, 1e7);
    s.param("stamp_jitter", 0.0, "s", "Fault: 1-sigma noise on every timestamp").range(0, 10);
    s.param("stamp_backwards", 0.0, "", "Fault: probability a message is stamped before the previous one").range(0, 1);
    StampRegulariser::declare(s);  // the robot's drivers: they stamp what the sensors give them
    s.param("encoder_glitch", 0.0, "", "Fault: probability an odometry reading jumps").range(0, 1);
    s.publishes_port<msgs::laser_scan_t>("scan", "Laser scans (stamped at acquisition, delivered after the latency)");
    s.publishes_port<msgs::odometry_t>("odometry", "Wheel odometry");
    s.publishes_port<msgs::imu_t>("imu", "Inertial readings");
    s.publishes_port<msgs::sonar_ring_t>("sonar", "Sonar rings");
    s.publishes_port<msgs::ground_truth_t>("ground_truth", "True 3-D pose");
    s.publishes_port<msgs::sim_status_t>("status", "Collisions, distance, time stuck");
    s.subscribes_port<msgs::cmd_vel_t>("cmd_vel", "Velocity commands (closed loop)", false);
    s.subscribes_port<msgs::explorer_state_t>("explorer_state", "Explorer state: the run ends when it is done", false);
    return s;
  }

  explicit Simulator(NodeContext& ctx) : ctx_(ctx), stamps_(StampRegulariser::options_from(ctx.params())) {
    const Params& p = ctx.params();
    if (p.get_string("world").empty()) throw InputError(SourceLocation("simulator"), "parameter 'world' is required");
    world_ = std::make_unique<world::World>(world::load_world(p.get_string("world")));
    sim::SimulationOptions options;
    options.faults.laser_dropout = p.get_double("laser_dropout");
    options.faults.laser_nan = p.get_double("laser_nan");
    options.faults.laser_inf = p.get_double("laser_inf");
    const auto& outages = p.get_doubles("imu_outages");
    if (outages.size() % 2)
      throw InputError(SourceLocation("simulator"), "imu_outages: expected pairs [t0, t1, ...]");
    for (std::size_t i = 0; i + 1 < outages.size(); i += 2) options.faults.imu_outages.emplace_back(outages[i], outages[i + 1]);
    options.faults.stamp_jitter = p.get_double("stamp_jitter");
    options.faults.stamp_backwards = p.get_double("stamp_backwards");
    options.faults.encoder_glitch = p.get_double("encoder_glitch");
    sim_ = std::make_unique<sim::Simulation>(*world_, ctx.robot(), options, ctx.seed());

    std::vector<sim::Vec2> route_points;
    if (!p.get_string("route").empty()) {
      sim::Route route = sim::load_route(p.get_string("route"), *world_);
      route_points = route.waypoints;
      follower_ = std::make_unique<sim::RouteFollower>(std::move(route), ctx.robot().base);
    }
    duration_us_ = static_cast<int64_t>(p.get_double("duration") * 1e6);
    cmd_timeout_us_ = static_cast<int64_t>(p.get_double("cmd_timeout") * 1e6);
    if (!follower_ && !ctx.subscribes("cmd_vel"))
      throw InputError(SourceLocation("simulator"),
                       "nothing drives the robot: give a 'route' or wire the cmd_vel input");
    if (!follower_ && duration_us_ == 0 && !ctx.subscribes("explorer_state"))
      throw InputError(SourceLocation("simulator"),
                       "a run driven by cmd_vel needs a 'duration' or the explorer_state input to end");
    if (!p.get_string("world_png").empty())
      sim::render_world(*world_, sim_->terrain(), route_points, ctx.output_dir() / p.get_string("world_png"));

    ctx.subscribe<msgs::cmd_vel_t>("cmd_vel", [this](const msgs::cmd_vel_t& c) {
      cmd_ = c;
      cmd_time_us_ = sim_->now_us();
      has_cmd_ = true;
    });
    ctx.subscribe<msgs::explorer_state_t>("explorer_state", [this](const msgs::explorer_state_t& s) {
      if (s.status != "exploring" && s.status != "returning" && !explorer_done_) {
        explorer_done_ = true;
        ctx_.metrics().set("explorer_end_s", sim_->now_us() * 1e-6);
      }
    });
    auto scan = ctx.publisher<msgs::laser_scan_t>("scan");
    auto odometry = ctx.publisher<msgs::odometry_t>("odometry");
    auto imu = ctx.publisher<msgs::imu_t>("imu");
    auto sonar = ctx.publisher<msgs::sonar_ring_t>("sonar");
    auto truth = ctx.publisher<msgs::ground_truth_t>("ground_truth");
    auto status = ctx.publisher<msgs::sim_status_t>("status");
    // The sensors' stamps as the robot's drivers would hand them on; the
    // ground truth is the simulation's own clock.
    sink_.scan = restamping(scan, "scan");
    sink_.odometry = restamping(odometry, "odometry");
    sink_.imu = restamping(imu, "imu");
    sink_.sonar = [sonar](const msgs::sonar_ring_t& m) { sonar.publish(m); };
    sink_.ground_truth = [truth](const msgs::ground_truth_t& m) { truth.publish(m); };
    sink_.status = [status](const msgs::sim_status_t& m) { status.publish(m); };
  }

  std::optional<int64_t> next_utime() override {
    if (finished_) return std::nullopt;
    return sim_->utime(sim_->next_event_us());
  }

  void step() override {
    drive();
    sim_->step(sink_);
    const bool out_of_time = duration_us_ > 0 && sim_->now_us() >= duration_us_;
    const bool route_done = follower_ && (follower_->done() || follower_->stalled());
    if (follower_ && follower_->stalled())
      ctx_.metrics().fault("route_blocked", "the route is blocked near (" + std::to_string(sim_->pose().x) + ", " +
                                                std::to_string(sim_->pose().y) + "): no progress for 60 s; ending the run");
    if (out_of_time || route_done || explorer_done_) {
      sim_->set_command(0, 0);
      sim_->flush(sink_);
      finished_ = true;
    }
  }

  // Along the route, or through the duration, whichever is further; an
  // explorer's budget is the explorer's to tell.
  std::optional<double> fraction_done() const override {
    std::optional<double> f;
    if (follower_ && follower_->length() > 0) f = follower_->progress() / follower_->length();
    if (duration_us_ > 0) f = std::max(f.value_or(0.0), static_cast<double>(sim_->now_us()) / static_cast<double>(duration_us_));
    if (finished_) f = 1.0;
    if (f) f = std::min(1.0, *f);
    return f;
  }

  void finish() override {
    const auto& s = sim_->stats();
    auto& m = ctx_.metrics();
    m.count("scans", s.scans);
    m.count("scans_dropped", s.scans_dropped);
    m.count("imu_samples", s.imu_samples);
    m.count("odometry_samples", s.odometry_samples);
    m.count("collisions", s.collisions);
    m.count("no_go_entries", s.no_go_entries);
    m.set("distance_m", s.distance);
    m.set("stuck_s", s.stuck_time);
    m.set("duration_s", sim_->now_us() * 1e-6);
    if (follower_) m.set("route_completed", follower_->done() ? 1.0 : 0.0);
    stamps_.report(m);
  }

 private:
  // Publishes a sensor's messages with the stamps its driver gives them.
  template <class Msg>
  std::function<void(const Msg&)> restamping(Publisher<Msg> publisher, const char* stream) {
    return [this, publisher, stream](Msg m) {
      m.utime = stamps_.regularise(stream, m.utime, ctx_.metrics());
      publisher.publish(m);
    };
  }

  void drive() {
    if (follower_) {
      const sim::Command c = follower_->command(sim_->pose(), sim_->now_us() * 1e-6);
      sim_->set_command(c.v, c.w);
      return;
    }
    if (has_cmd_ && sim_->now_us() - cmd_time_us_ <= cmd_timeout_us_) sim_->set_command(cmd_.v, cmd_.w);
    else sim_->set_command(0, 0);
  }

  NodeContext& ctx_;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<sim::RouteFollower> follower_;
  sim::SensorSink sink_;
  StampRegulariser stamps_;
  msgs::cmd_vel_t cmd_{};
  int64_t cmd_time_us_ = 0, duration_us_ = 0, cmd_timeout_us_ = 0;
  bool has_cmd_ = false, finished_ = false, explorer_done_ = false;
};

}  // namespace wallslam::sources

WALLSLAM_PLUGIN(wallslam::sources::Simulator)
