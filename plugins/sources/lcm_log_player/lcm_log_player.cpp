// lcm_log_player: replays an LCM event log onto the bus (see README.md).

#include <lcm/lcm.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "wallslam/registry.hpp"

namespace wallslam::sources {

using namespace core;

class LcmLogPlayer : public SourceNode {
 public:
  static PluginSpec spec() {
    PluginSpec s("lcm_log_player", PluginKind::Source,
                 "Replays an LCM log (from `wallslam run --record` or lcm-logger): each wired port "
                 "replays the log channel of the same name");
    s.path("file", "", "LCM event log to replay");
    s.param("max_events", 0, "", "Stop after this many events of the wired channels (0: all)").range(0, 1e15);
    s.publishes_port<msgs::laser_scan_t>("scan", "Laser scans");
    s.publishes_port<msgs::odometry_t>("odometry", "Odometry");
    s.publishes_port<msgs::imu_t>("imu", "Inertial readings");
    s.publishes_port<msgs::sonar_ring_t>("sonar", "Sonar rings");
    s.publishes_port<msgs::ground_truth_t>("ground_truth", "Ground truth");
    s.publishes_port<msgs::landmark_observations_t>("landmarks", "Landmark observations");
    s.publishes_port<msgs::motion_t>("motion", "Dead-reckoned motion");
    s.publishes_port<msgs::wall_observations_t>("walls", "Wall observations");
    s.publishes_port<msgs::pose_t>("pose", "Poses");
    s.publishes_port<msgs::pose_prior_t>("prior", "Filter priors");
    s.publishes_port<msgs::map_t>("map", "Maps");
    s.publishes_port<msgs::cmd_vel_t>("cmd_vel", "Velocity commands");
    return s;
  }

  explicit LcmLogPlayer(NodeContext& ctx) : ctx_(ctx) {
    const std::string& file = ctx.params().get_string("file");
    if (file.empty()) throw InputError(SourceLocation("lcm_log_player"), "parameter 'file' is required");
    log_ = lcm_eventlog_create(file.c_str(), "r");
    if (!log_) throw InputError(SourceLocation(file), "cannot open LCM log");
    file_ = file;
    std::error_code ec;
    file_size_ = std::filesystem::file_size(file, ec);
    max_events_ = ctx.params().get_int("max_events");
    for (const auto& port : ctx.spec().publishes) {
      if (!ctx.publishes(port.name)) continue;
      wire(port, ctx);
    }
    advance();
  }

  ~LcmLogPlayer() override {
    if (event_) lcm_eventlog_free_event(event_);
    if (log_) lcm_eventlog_destroy(log_);
  }

  std::optional<int64_t> next_utime() override {
    if (!event_) return std::nullopt;
    return event_->timestamp;
  }

  std::optional<double> fraction_done() const override {
    if (!event_ || file_size_ == 0) return 1.0;
    const off_t at = ftello(log_->f);
    return at > 0 ? std::min(1.0, static_cast<double>(at) / static_cast<double>(file_size_)) : 0.0;
  }

  void step() override {
    const auto& channel = channels_.at(event_->channel);
    channel.publish(event_->data, static_cast<std::size_t>(event_->datalen));
    ctx_.metrics().count("events");
    ++played_;
    advance();
  }

 private:
  struct Channel {
    int64_t hash;
    std::function<void(const void*, std::size_t)> publish;
  };

  template <class Msg>
  void wire_as(const std::string& port, NodeContext& ctx) {
    auto pub = ctx.publisher<Msg>(port);
    channels_[pub.channel()] = Channel{Msg::getHash(), [pub](const void* data, std::size_t size) {
                                         Msg m;
                                         if (m.decode(data, 0, static_cast<int>(size)) >= 0) pub.publish(m);
                                       }};
  }

  void wire(const PortSpec& port, NodeContext& ctx) {
    const std::string& n = port.name;
    if (n == "scan") wire_as<msgs::laser_scan_t>(n, ctx);
    else if (n == "odometry") wire_as<msgs::odometry_t>(n, ctx);
    else if (n == "imu") wire_as<msgs::imu_t>(n, ctx);
    else if (n == "sonar") wire_as<msgs::sonar_ring_t>(n, ctx);
    else if (n == "ground_truth") wire_as<msgs::ground_truth_t>(n, ctx);
    else if (n == "landmarks") wire_as<msgs::landmark_observations_t>(n, ctx);
    else if (n == "motion") wire_as<msgs::motion_t>(n, ctx);
    else if (n == "walls") wire_as<msgs::wall_observations_t>(n, ctx);
    else if (n == "pose") wire_as<msgs::pose_t>(n, ctx);
    else if (n == "prior") wire_as<msgs::pose_prior_t>(n, ctx);
    else if (n == "map") wire_as<msgs::map_t>(n, ctx);
    else if (n == "cmd_vel") wire_as<msgs::cmd_vel_t>(n, ctx);
  }

  static int64_t message_hash(const lcm_eventlog_event_t* ev) {
    if (ev->datalen < 8) return 0;
    const auto* b = static_cast<const uint8_t*>(ev->data);
    uint64_t h = 0;
    for (int i = 0; i < 8; ++i) h = (h << 8) | b[i];  // LCM writes the fingerprint big-endian
    return static_cast<int64_t>(h);
  }

  void advance() {
    if (event_) lcm_eventlog_free_event(event_);
    event_ = nullptr;
    if (max_events_ && played_ >= max_events_) return;
    while (lcm_eventlog_event_t* ev = lcm_eventlog_read_next_event(log_)) {
      auto it = channels_.find(ev->channel);
      if (it == channels_.end()) {
        lcm_eventlog_free_event(ev);
        continue;
      }
      if (message_hash(ev) != it->second.hash) {
        ctx_.metrics().fault("type_mismatch", file_ + ": event " + std::to_string(ev->eventnum) +
                                                  " on " + ev->channel + " is not the type its port carries");
        lcm_eventlog_free_event(ev);
        continue;
      }
      if (ev->timestamp < last_time_)
        ctx_.metrics().fault("time_backwards", file_ + ": event " + std::to_string(ev->eventnum) +
                                                   " is older than the one before");
      last_time_ = std::max(last_time_, ev->timestamp);
      event_ = ev;
      return;
    }
  }

  NodeContext& ctx_;
  std::string file_;
  uintmax_t file_size_ = 0;
  lcm_eventlog_t* log_ = nullptr;
  lcm_eventlog_event_t* event_ = nullptr;
  std::map<std::string, Channel> channels_;
  long long max_events_ = 0, played_ = 0;
  int64_t last_time_ = 0;
};

}  // namespace wallslam::sources

WALLSLAM_PLUGIN(wallslam::sources::LcmLogPlayer)
