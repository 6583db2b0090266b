#pragma once
// The plugin API. A plugin is a shared library with one exported entry that
// registers one or more PluginSpecs. A spec says what the plugin is (kind,
// summary), what it takes (parameters) and what it reads and writes (ports);
// the pipeline wires ports to channels. At run time the plugin's factory gets a
// NodeContext with typed publish/subscribe handles for the wired ports.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "wallslam/bus.hpp"
#include "wallslam/metrics.hpp"
#include "wallslam/node_worker.hpp"
#include "wallslam/params.hpp"
#include "wallslam/robot.hpp"

namespace wallslam::core {

enum class PluginKind { Source, Feature, Filter, Explore, Sink };
const char* to_string(PluginKind kind);

// One input or output of a plugin, carrying one LCM message type.
struct PortSpec {
  std::string name;
  std::string type_name;  // LCM type, e.g. "laser_scan_t"
  int64_t type_hash = 0;  // LCM fingerprint: the message version
  std::string doc;
  bool required = true;   // must be wired in the pipeline
};

class ParamBuilder;

struct PluginSpec {
  std::string name;
  PluginKind kind = PluginKind::Filter;
  std::string summary;  // one line
  std::vector<ParamSpec> params;
  std::vector<PortSpec> publishes;
  std::vector<PortSpec> subscribes;

  PluginSpec(std::string name_, PluginKind kind_, std::string summary_)
      : name(std::move(name_)), kind(kind_), summary(std::move(summary_)) {}

  // Declares a parameter; the type follows the default's C++ type.
  ParamBuilder param(const std::string& name, double default_value, const std::string& unit,
                     const std::string& doc);
  ParamBuilder param(const std::string& name, int default_value, const std::string& unit,
                     const std::string& doc);
  ParamBuilder param(const std::string& name, bool default_value, const std::string& unit,
                     const std::string& doc);
  ParamBuilder param(const std::string& name, const char* default_value, const std::string& unit,
                     const std::string& doc);
  ParamBuilder param(const std::string& name, std::vector<double> default_value,
                     const std::string& unit, const std::string& doc);
  ParamBuilder param(const std::string& name, std::vector<std::string> default_value,
                     const std::string& unit, const std::string& doc);
  // A parameter naming an input file (resolved against the working directory,
  // then the directory of the YAML file that set it).
  ParamBuilder path(const std::string& name, const std::string& default_value,
                    const std::string& doc);
  // A string parameter restricted to `choices`.
  ParamBuilder choice(const std::string& name, const std::string& default_value,
                      std::vector<std::string> choices, const std::string& doc);

  template <class Msg>
  PluginSpec& publishes_port(const std::string& port, const std::string& doc, bool required = false) {
    publishes.push_back({port, Msg::getTypeName(), Msg::getHash(), doc, required});
    return *this;
  }
  template <class Msg>
  PluginSpec& subscribes_port(const std::string& port, const std::string& doc, bool required = true) {
    subscribes.push_back({port, Msg::getTypeName(), Msg::getHash(), doc, required});
    return *this;
  }

  const ParamSpec* find_param(const std::string& name) const;
  std::vector<std::string> param_names() const;
  const PortSpec* find_publish(const std::string& port) const;
  const PortSpec* find_subscribe(const std::string& port) const;
};

// Fluent refinement of the parameter just declared.
class ParamBuilder {
 public:
  explicit ParamBuilder(ParamSpec& spec) : spec_(spec) {}
  ParamBuilder& min(double v) { spec_.min = v; return *this; }
  ParamBuilder& max(double v) { spec_.max = v; return *this; }
  ParamBuilder& range(double lo, double hi) { spec_.min = lo; spec_.max = hi; return *this; }
  ParamBuilder& size(std::size_t n) { spec_.list_size = n; return *this; }
  ParamBuilder& check(std::function<void(const std::string&)> parse) { spec_.check = std::move(parse); return *this; }

 private:
  ParamSpec& spec_;
};

// Sends one message type on the channel a port is wired to. A publisher of an
// unwired optional port is inert.
template <class Msg>
class Publisher {
 public:
  Publisher() = default;
  Publisher(Bus* bus, std::string channel) : bus_(bus), channel_(std::move(channel)) {}
  bool wired() const { return bus_ != nullptr; }
  const std::string& channel() const { return channel_; }
  void publish(const Msg& msg) const {
    if (bus_) bus_->publish_message(channel_, msg);
  }

 private:
  Bus* bus_ = nullptr;
  std::string channel_;
};

// What a node gets from the pipeline when it is created.
class NodeContext {
 public:
  struct Wiring {
    std::map<std::string, std::string> publishes;   // port -> channel
    std::map<std::string, std::string> subscribes;  // port -> channel
  };

  NodeContext(std::string name, const PluginSpec& spec, Params params, Wiring wiring, Bus& bus,
              const RobotModel& robot, uint64_t seed, std::filesystem::path output_dir,
              NodeMetrics& metrics);

  const std::string& name() const { return name_; }
  const PluginSpec& spec() const { return spec_; }
  const Params& params() const { return params_; }
  const RobotModel& robot() const { return robot_; }
  // Seed for this node's random choices: derived from the pipeline seed and
  // the node's name, so nodes draw independent streams.
  uint64_t seed() const { return seed_; }
  const std::filesystem::path& output_dir() const { return output_dir_; }
  NodeMetrics& metrics() { return metrics_; }
  // Which run this is, in one line for the pictures' subtitles: the
  // pipeline, its seed and the sources' inputs (set by the runner).
  const std::string& run_label() const { return run_label_; }
  void set_run_label(std::string label) { run_label_ = std::move(label); }

  bool publishes(const std::string& port) const;
  bool subscribes(const std::string& port) const;

  // Delivers what has been published so far, and what that sets off,
  // before the node goes on. For a node that publishes several messages in
  // one call whose answers must come back in between — in finish(), say,
  // where the runner delivers only after the call. Never from a handler.
  void settle() { bus_.drain(); }

  template <class Msg>
  Publisher<Msg> publisher(const std::string& port) {
    check_port(port, Msg::getHash(), /*publish=*/true);
    auto it = wiring_.publishes.find(port);
    if (it == wiring_.publishes.end()) return Publisher<Msg>();
    return Publisher<Msg>(&bus_, it->second);
  }

  // Calls `handler(const Msg&)` for every message on the wired channel; does
  // nothing if the optional port is unwired. Messages of another type on the
  // channel are counted as faults and dropped.
  // On a node with a thread of its own (run_on_own_thread), the handler
  // runs there, in the messages' order.
  template <class Msg, class Handler>
  void subscribe(const std::string& port, Handler&& handler) {
    check_port(port, Msg::getHash(), /*publish=*/false);
    auto it = wiring_.subscribes.find(port);
    if (it == wiring_.subscribes.end()) return;
    auto fn = std::function<void(const Msg&)>(std::forward<Handler>(handler));
    NodeMetrics* metrics = &metrics_;
    std::string channel = it->second;
    auto deliver = [fn, metrics, channel, port](const uint8_t* data, std::size_t size) {
      metrics->received(port);
      Msg msg;
      if (msg.decode(data, 0, static_cast<int>(size)) < 0) {
        metrics->dropped("bad_message", port,
                         "channel " + channel + " carried a message that is not " + std::string(Msg::getTypeName()));
        return;
      }
      ScopedStageTimer timer(*metrics);
      fn(msg);
    };
    NodeWorker* worker = worker_.get();
    if (!worker) {
      bus_.subscribe(channel, deliver);
      return;
    }
    bus_.subscribe(channel, [deliver, worker](const uint8_t* data, std::size_t size) {
      worker->post([deliver, bytes = std::vector<uint8_t>(data, data + size)] { deliver(bytes.data(), bytes.size()); });
    });
  }

  // The node's handlers on a thread of its own (`thread: true`; see
  // node_worker.hpp): before the node subscribes, for a node that
  // publishes nothing.
  void run_on_own_thread() { worker_ = std::make_unique<NodeWorker>(); }
  // Waits for the node's thread to handle every message delivered so far
  // (before its finish()); throws what a handler threw.
  void drain_own_thread() {
    if (worker_) worker_->drain();
  }
  // Runs `job` on the node's thread after what it has been handed so far
  // (false: no thread of its own); throws what a handler threw before.
  bool post_to_own_thread(std::function<void()> job) {
    if (!worker_) return false;
    worker_->post(std::move(job));
    return true;
  }
  // Ends the thread, leaving undone what it has not begun.
  void stop_own_thread() { worker_.reset(); }

 private:
  void check_port(const std::string& port, int64_t hash, bool publish) const;

  std::string name_;
  const PluginSpec& spec_;
  Params params_;
  Wiring wiring_;
  Bus& bus_;
  const RobotModel& robot_;
  uint64_t seed_;
  std::filesystem::path output_dir_;
  NodeMetrics& metrics_;
  std::string run_label_;
  std::unique_ptr<NodeWorker> worker_;
};

// Every plugin instance. Sinks flush in finish(); the runner calls it once at
// the end of a run, also after an interrupt.
class Node {
 public:
  virtual ~Node() = default;
  virtual void finish() {}
  // How much of the run's work is behind, in [0, 1], for a node that knows
  // (a log player: the part of its file read; a route's length; an explorer's
  // time budget). The run's progress shows the largest of them.
  virtual std::optional<double> fraction_done() const { return std::nullopt; }
};

// A node that produces data on its own clock (rawlog, simulator, ...). The
// runner repeatedly steps the source whose next emission is earliest and
// delivers everything it published before stepping again.
class SourceNode : public Node {
 public:
  // Time (us) of the next emission, or nullopt when the source is exhausted.
  virtual std::optional<int64_t> next_utime() = 0;
  // Emits the messages due at next_utime().
  virtual void step() = 0;
};

using NodeFactory = std::function<std::unique_ptr<Node>(NodeContext&)>;

}  // namespace wallslam::core
