#pragma once
// Small in-process plugins for testing the registry, pipelines and runner
// without loading shared libraries.

#include <algorithm>
#include <thread>
#include <vector>

#include "wallslam/registry.hpp"

namespace wallslam::test {

// Emits `count` scans, one per 100 ms, each with ranges = {seq}.
class CountingSource : public core::SourceNode {
 public:
  static core::PluginSpec spec() {
    core::PluginSpec s("counting_source", core::PluginKind::Source, "emits numbered scans");
    s.param("count", 5, "", "how many scans").min(0);
    s.publishes_port<core::msgs::laser_scan_t>("scan", "scans");
    return s;
  }
  explicit CountingSource(core::NodeContext& ctx)
      : pub_(ctx.publisher<core::msgs::laser_scan_t>("scan")), count_(ctx.params().get_int("count")) {}
  std::optional<int64_t> next_utime() override {
    if (seq_ >= count_) return std::nullopt;
    return 1000000 + seq_ * 100000;
  }
  void step() override {
    core::msgs::laser_scan_t m{};
    m.utime = *next_utime();
    m.seq = static_cast<int32_t>(seq_);
    m.ranges = {static_cast<float>(seq_)};
    m.nranges = 1;
    pub_.publish(m);
    ++seq_;
  }

 private:
  core::Publisher<core::msgs::laser_scan_t> pub_;
  long long count_;
  long long seq_ = 0;
};

// Turns every scan into a pose whose x is the scan's seq * gain, and
// publishes two poses for each scan (checks ordering of cascades).
class Relay : public core::Node {
 public:
  static core::PluginSpec spec() {
    core::PluginSpec s("relay", core::PluginKind::Filter, "scan -> pose");
    s.param("gain", 1.0, "", "scale").min(0);
    s.param("visible_map_max_walls", 40, "walls", "a parameter with a long name");
    s.choice("mode", "fast", {"fast", "slow"}, "a choice");
    s.param("enabled", true, "", "a flag");
    s.param("pair", "a,b", "", "two names and a comma between").check([](const std::string& v) {
      if (std::count(v.begin(), v.end(), ',') != 1)
        throw core::InputError(core::SourceLocation("pair"), "'" + v + "' is not NAME,NAME");
    });
    s.subscribes_port<core::msgs::laser_scan_t>("scan", "scans");
    s.subscribes_port<core::msgs::odometry_t>("odometry", "odometry", false);
    s.publishes_port<core::msgs::pose_t>("pose", "poses");
    return s;
  }
  explicit Relay(core::NodeContext& ctx) : pub_(ctx.publisher<core::msgs::pose_t>("pose")) {
    const double gain = ctx.params().get_double("gain");
    ctx.subscribe<core::msgs::laser_scan_t>("scan", [this, gain](const core::msgs::laser_scan_t& s) {
      for (int k = 0; k < 2; ++k) {
        core::msgs::pose_t p{};
        p.utime = s.utime;
        p.x = s.seq * gain;
        p.y = k;
        pub_.publish(p);
      }
    });
  }

 private:
  core::Publisher<core::msgs::pose_t> pub_;
};

// Records what it receives, in order, into a shared log.
class Recorder : public core::Node {
 public:
  static std::vector<std::string>& log() {
    static std::vector<std::string> l;
    return l;
  }
  static core::PluginSpec spec() {
    core::PluginSpec s("recorder", core::PluginKind::Sink, "records messages");
    s.subscribes_port<core::msgs::pose_t>("pose", "poses", false);
    s.subscribes_port<core::msgs::laser_scan_t>("scan", "scans", false);
    return s;
  }
  explicit Recorder(core::NodeContext& ctx) {
    ctx.subscribe<core::msgs::pose_t>("pose", [](const core::msgs::pose_t& p) {
      log().push_back("pose " + std::to_string(int(p.x)) + "." + std::to_string(int(p.y)));
    });
    ctx.subscribe<core::msgs::laser_scan_t>("scan", [](const core::msgs::laser_scan_t& s) {
      log().push_back("scan " + std::to_string(s.seq));
    });
  }
  void finish() override {
    log().push_back("finish");
    finish_thread() = std::this_thread::get_id();
  }
  // The thread the last finish() ran on.
  static std::thread::id& finish_thread() {
    static std::thread::id id;
    return id;
  }
};

inline core::Registry fake_registry() {
  core::Registry r;
  core::register_plugin_classes<CountingSource, Relay, Recorder>(r);
  return r;
}

}  // namespace wallslam::test
