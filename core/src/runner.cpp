#include "wallslam/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "wallslam/clock.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/io/json_text.hpp"
#include "wallslam/progress.hpp"
#include "wallslam/watchdog.hpp"
#include "wallslam/random.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::core {

namespace fs = std::filesystem;

std::atomic<bool>& interrupt_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

// The first signal asks the run to stop after the current step and write
// what it has; a second one, while that is pending (a step that does not
// return), ends the process at once.
extern "C" void wallslam_on_signal(int sig) {
  if (interrupt_flag().exchange(true)) _exit(128 + sig);
}

void install_interrupt_handlers() {
  std::signal(SIGINT, wallslam_on_signal);
  std::signal(SIGTERM, wallslam_on_signal);
}

namespace {

const char* kControlChannel = "WALLSLAM_CONTROL";

struct Instance {
  Instance() = default;
  Instance(Instance&&) = default;
  Instance& operator=(Instance&&) = default;
  // A node's own thread ends before the node it works for.
  ~Instance() {
    if (context) context->stop_own_thread();
  }
  const NodePlan* plan = nullptr;
  std::unique_ptr<NodeMetrics> metrics;
  std::unique_ptr<NodeContext> context;
  std::unique_ptr<Node> node;
  SourceNode* source = nullptr;
  bool finished = false;
  // Set when its finish() was handed to its own thread: whether it has run there.
  std::shared_ptr<std::atomic<bool>> finished_beside;
};

// Whether every node of `nodes` that publishes on a channel `i` subscribes
// to has finished: then no message will reach `i` any more.
bool inputs_finished(const Instance& i, const std::vector<Instance>& nodes) {
  for (const auto& [port, channel] : i.plan->wiring.subscribes)
    for (const auto& other : nodes) {
      if (&other == &i || other.finished) continue;
      for (const auto& [out_port, out_channel] : other.plan->wiring.publishes)
        if (out_channel == channel) return false;
    }
  return true;
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Keeps the processes of a split run in step (see runner.hpp).
class SplitCoordinator {
 public:
  // `finish_node` runs the finish() of a node of this process when the
  // driver asks for it.
  SplitCoordinator(Bus& bus, const PipelinePlan& plan, const std::vector<Instance>& local,
                   double timeout_s, std::function<void(const std::string&)> finish_node)
      : bus_(bus), timeout_s_(timeout_s), finish_node_(std::move(finish_node)) {
    pid_ = static_cast<int64_t>(mix_seed(static_cast<uint64_t>(getpid()) ^
                                         static_cast<uint64_t>(Clock::now().time_since_epoch().count())) >>
                                1);
    for (const auto& i : local) {
      local_names_.push_back(i.plan->name);
      if (i.source) local_sources_.push_back(i.plan->name);
    }
    for (const auto& n : plan.nodes) {
      for (const auto* ports : {&n.wiring.publishes, &n.wiring.subscribes})
        for (const auto& [port, channel] : *ports) channels_.insert(channel);
      bool here = false;
      for (const auto& l : local_names_) here = here || l == n.name;
      if (!here) {
        remote_.insert(n.name);
        if (n.plugin->spec.kind == PluginKind::Source) remote_sources_.insert(n.name);
      }
    }
    bus_.subscribe(kControlChannel, [this](const uint8_t* d, std::size_t n) { on_control(d, n); });
    // Every message on the pipeline's channels this process has received,
    // whoever sent it (not LCM's own, such as its self-test): the quiescence
    // test of sync() compares it with what everyone has sent.
    bus_.subscribe_all([this](const std::string& channel, const uint8_t*, std::size_t) {
      if (channels_.count(channel)) ++received_;
    });
  }

  bool driver() const { return !local_sources_.empty(); }

  // Driver: wait until every remote node has announced itself.
  void wait_for_peers() {
    const auto t0 = Clock::now();
    while (!remote_covered()) {
      if (interrupt_flag()) throw std::runtime_error("interrupted while waiting for peers");
      if (seconds_since(t0) > timeout_s_)
        throw std::runtime_error("timed out after " + std::to_string(int(timeout_s_)) +
                                 " s waiting for nodes " + missing_remote() +
                                 " (start them with `wallslam run PIPELINE --only ...` on the same transport)");
      bus_.handle(50);
    }
    send(msgs::control_t::KIND_START, 0, {});
  }

  // Peer: announce until the driver starts, then handle messages until every
  // remote source has ended.
  void serve() {
    auto last_announce = Clock::now() - std::chrono::seconds(1);
    auto last_message = Clock::now();
    while (!(started_ && ended_sources_ >= remote_sources_.size())) {
      if (interrupt_flag()) return;
      if (!started_ && seconds_since(last_announce) > 0.2) {
        send(msgs::control_t::KIND_READY, 0, local_names_);
        last_announce = Clock::now();
      }
      if (bus_.handle(started_ ? 5 : 50)) {
        last_message = Clock::now();
        continue;
      }
      if (seconds_since(last_message) > timeout_s_)
        throw std::runtime_error("no message from the source process for " +
                                 std::to_string(int(timeout_s_)) + " s");
    }
  }

  // Driver: after a step, wait until it has settled everywhere: rounds of
  // SYNC, each answered at once by every peer with how many data messages
  // it has sent and received, until every process has received every
  // message anyone sent (a chain of reactions across processes takes a
  // round per hop). A message lost on the way never settles, and ends the
  // run at the timeout rather than leaving a silent gap.
  void sync() {
    const auto t0 = Clock::now();
    for (;;) {
      const int64_t seq = ++seq_;
      send(msgs::control_t::KIND_SYNC, seq, {});
      const auto round_start = Clock::now();
      auto sent = round_start;
      while (!(own_sync_seen_ >= seq && all_acked(seq))) {
        // Sent again while waiting: a SYNC lost on the way is not the end,
        // and the peers hear that the driver is alive while one of them is
        // slow to answer (or dead).
        if (seconds_since(sent) > kResendSeconds) {
          send(msgs::control_t::KIND_SYNC, seq, {});
          sent = Clock::now();
        }
        // Timed from this round: rounds that are answered but never settle
        // are lost messages (below), not a silent peer.
        if (seconds_since(round_start) > timeout_s_)
          throw std::runtime_error("a peer process stopped answering (no ACK for " + std::to_string(int(timeout_s_)) +
                                   " s)");
        bus_.handle(5);
      }
      if (settled()) return;
      if (seconds_since(t0) > timeout_s_)
        throw std::runtime_error("messages were lost on the transport: after " + std::to_string(int(timeout_s_)) +
                                 " s not every process has received what the others sent");
    }
  }

  // Driver: a remote node's finish(), then the settling of what it sent.
  void finish_remote(const std::string& node) {
    send(msgs::control_t::KIND_FINISH, 0, {node});
    sync();
  }

  // Driver: the end; `reason` says why it came early (interrupted, a bad
  // record, a peer lost), so that the peers do not end as if all went well.
  void end_of_stream(const std::string& reason) {
    reason_ = reason;
    send(msgs::control_t::KIND_EOS, seq_ + 1, local_sources_);
    reason_.clear();
    bus_.drain();
  }

  // Peer: why the driver ended the run early, if it did.
  const std::string& driver_reason() const { return driver_reason_; }

  bool remote(const std::string& node) const { return remote_.count(node) > 0; }

 private:
  void send(int8_t kind, int64_t seq, const std::vector<std::string>& names) {
    msgs::control_t m{};
    m.utime = 0;
    m.kind = kind;
    m.process_id = pid_;
    m.seq = seq;
    m.names = names;
    m.nnames = static_cast<int32_t>(names.size());
    m.published = data_published();
    m.received = received_;
    m.reason = reason_;
    ++control_sent_;
    bus_.publish_message(kControlChannel, m);
  }

  int64_t data_published() const { return static_cast<int64_t>(bus_.messages_published()) - control_sent_; }

  // Every process, this one included, has received all that all have sent
  // (as of their answers to the last SYNC).
  bool settled() const {
    int64_t sent = own_published_;
    for (const auto& [pid, c] : peers_) sent += c.published;
    if (own_received_ != sent) return false;
    for (const auto& [pid, c] : peers_)
      if (c.received != sent) return false;
    return true;
  }


  void on_control(const uint8_t* data, std::size_t size) {
    msgs::control_t m;
    if (m.decode(data, 0, static_cast<int>(size)) < 0) return;
    if (m.process_id == pid_) {
      if (m.kind == msgs::control_t::KIND_SYNC) {
        own_sync_seen_ = m.seq;
        own_published_ = data_published();
        own_received_ = received_;
      }
      return;
    }
    switch (m.kind) {
      case msgs::control_t::KIND_READY:
        peers_.try_emplace(m.process_id);
        for (const auto& n : m.names) announced_.insert(n);
        break;
      case msgs::control_t::KIND_START: started_ = true; break;
      // Everything sent before the SYNC has been handled (one thread, in
      // order), so the counts are those of a process that has done its part.
      case msgs::control_t::KIND_SYNC: send(msgs::control_t::KIND_ACK, m.seq, {}); break;
      case msgs::control_t::KIND_ACK:
        if (auto p = peers_.find(m.process_id); p != peers_.end()) p->second = {m.seq, m.published, m.received};
        break;
      case msgs::control_t::KIND_FINISH:
        for (const auto& n : m.names)
          if (!remote_.count(n)) finish_node_(n);
        break;
      case msgs::control_t::KIND_EOS:
        ended_sources_ += m.names.size();
        if (!m.reason.empty()) driver_reason_ = m.reason;
        break;
      default: break;
    }
  }

  bool remote_covered() const {
    for (const auto& n : remote_)
      if (!announced_.count(n)) return false;
    return true;
  }
  std::string missing_remote() const {
    std::vector<std::string> missing;
    for (const auto& n : remote_)
      if (!announced_.count(n)) missing.push_back(n);
    return join(missing, ", ");
  }
  bool all_acked(int64_t seq) const {
    for (const auto& [pid, p] : peers_)
      if (p.acked < seq) return false;
    return true;
  }

  // A peer as of its last ACK: the SYNC it answered, its message counts.
  struct Peer {
    int64_t acked = 0, published = 0, received = 0;
  };
  static constexpr double kResendSeconds = 0.25;
  Bus& bus_;
  double timeout_s_;
  std::function<void(const std::string&)> finish_node_;
  int64_t pid_ = 0;
  int64_t received_ = 0, control_sent_ = 0, own_published_ = 0, own_received_ = 0;
  std::set<std::string> channels_;     // the pipeline's data channels
  std::string reason_, driver_reason_;
  std::vector<std::string> local_names_, local_sources_;
  std::set<std::string> remote_, remote_sources_, announced_;
  std::map<int64_t, Peer> peers_;  // by process id
  int64_t seq_ = 0, own_sync_seen_ = 0;
  bool started_ = false;
  std::size_t ended_sources_ = 0;
};

SourceNode* earliest_source(const std::vector<Instance>& nodes, int64_t* when) {
  SourceNode* best = nullptr;
  for (const auto& i : nodes) {
    if (!i.source) continue;
    const auto t = i.source->next_utime();
    if (t && (!best || *t < *when)) {
      best = i.source;
      *when = *t;
    }
  }
  return best;
}

// "slam_rawlog.yaml, seed 1: aces.rawlog": the pipeline, its seed and the
// files its sources read (their path parameters).
std::string run_label(const PipelinePlan& plan) {
  std::vector<std::string> inputs;
  for (const auto& n : plan.nodes) {
    if (n.plugin->spec.kind != PluginKind::Source) continue;
    for (const auto& p : n.plugin->spec.params) {
      if (p.type != ParamType::Path || !n.params.has(p.name)) continue;
      const auto* file = std::get_if<std::string>(&n.params.all().at(p.name));
      if (file && !file->empty()) inputs.push_back(fs::path(*file).filename().string());
    }
  }
  std::string label = plan.config.file.filename().string() + ", seed " + std::to_string(plan.config.seed);
  if (!inputs.empty()) label += ": " + join(inputs, ", ");
  return label;
}

std::optional<double> fraction_done(const std::vector<Instance>& nodes) {
  std::optional<double> best;
  for (const auto& i : nodes)
    if (const auto f = i.node->fraction_done()) best = std::max(best.value_or(0.0), *f);
  return best;
}

ProgressSample run_progress(const std::vector<Instance>& nodes, const RunReport& r, int64_t now, Clock::time_point t0) {
  ProgressSample s;
  s.elapsed_s = seconds_since(t0);
  s.fraction = fraction_done(nodes);
  s.input_s = r.source_steps ? utime_to_seconds(now - r.first_utime) : 0.0;
  s.count = r.source_steps;
  s.unit = "source steps";
  return s;
}

// "faults: none", or "faults: 12 (slam.walls_unmatched 10, dead_reckoning.extrapolated 2)".
std::string summarize_faults(const std::vector<Instance>& nodes) {
  std::vector<std::pair<int64_t, std::string>> all;
  int64_t total = 0;
  for (const auto& i : nodes)
    for (const auto& [kind, n] : i.metrics->fault_counts()) {
      all.emplace_back(n, i.plan->name + "." + kind);
      total += n;
    }
  if (all.empty()) return "faults: none";
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::string> parts;
  for (const auto& [n, name] : all) parts.push_back(name + " " + std::to_string(n));
  return "faults: " + std::to_string(total) + " (" + join(parts, ", ") + ")";
}

// A required input that got nothing in a run of some length: the sensor
// (or the node feeding it) is lost, and every output after it is empty.
constexpr uint64_t kStepsBeforeSilenceFails = 50;

// One line per silent channel at the root of the silence: channels whose
// publishers are silent themselves (everything after a lost laser) are left
// out, so the line names what was lost.
std::vector<std::string> silent_inputs(const std::vector<Instance>& nodes, const RunReport& report) {
  std::vector<std::string> out;
  if (report.source_steps < kStepsBeforeSilenceFails || report.interrupted) return out;
  std::map<std::string, std::vector<std::string>> silent;  // channel -> nodes waiting on it
  std::set<std::string> starved;                           // nodes with a silent wired input
  for (const auto& i : nodes)
    for (const auto& port : i.plan->plugin->spec.subscribes) {
      const auto wired = i.plan->wiring.subscribes.find(port.name);
      if (wired == i.plan->wiring.subscribes.end() || i.metrics->received_count(port.name) > 0) continue;
      starved.insert(i.plan->name);
      if (port.required) silent[wired->second].push_back(i.plan->name);
    }
  for (const auto& [channel, readers] : silent) {
    std::vector<std::string> publishers;
    bool downstream = false;
    for (const auto& i : nodes)
      for (const auto& [port, c] : i.plan->wiring.publishes)
        if (c == channel) {
          publishers.push_back(i.plan->name);
          downstream = downstream || starved.count(i.plan->name);
        }
    if (downstream) continue;
    out.push_back("channel " + channel + (publishers.empty() ? "" : " (from " + join(publishers, ", ") + ")") +
                  " carried nothing in " + std::to_string(report.source_steps) + " source steps, and " +
                  join(readers, ", ") + " need it: that sensor is lost");
  }
  return out;
}

std::vector<std::string> run_failures(const std::vector<Instance>& nodes, const RunReport& report, bool strict) {
  std::vector<std::string> failures = silent_inputs(nodes, report);
  for (const auto& i : nodes)
    if (auto f = i.metrics->failure()) failures.push_back(*f);
  if (strict && report.total_faults > 0) failures.push_back("--strict: " + report.fault_summary);
  return failures;
}

void write_metrics(const fs::path& file, const PipelinePlan& plan, const std::vector<Instance>& nodes,
                   const RunReport& report, bool with_timing, const std::string& error) {
  nlohmann::ordered_json j;
  j["pipeline"] = plan.config.file.filename().string();
  j["seed"] = plan.config.seed;
  j["run"] = run_label(plan);
  j["source_steps"] = report.source_steps;
  j["sim_duration_s"] = utime_to_seconds(report.last_utime - report.first_utime);
  j["interrupted"] = report.interrupted;
  if (report.stopped_at_max_input) j["stopped_at_max_seconds"] = true;
  if (!error.empty()) j["error"] = error;
  j["faults_total"] = report.total_faults;
  if (with_timing && report.slow_steps) j["slow_steps"] = report.slow_steps;  // timing: not reproducible
  nlohmann::ordered_json faults = nlohmann::ordered_json::object();
  for (const auto& i : nodes)
    for (const auto& [kind, n] : i.metrics->fault_counts()) faults[i.plan->name + "." + kind] = n;
  j["faults"] = faults;
  j["failures"] = report.failures;
  nlohmann::ordered_json per_node = nlohmann::ordered_json::object();
  for (const auto& i : nodes) {
    nlohmann::ordered_json n = i.metrics->to_json();
    n["plugin"] = i.plan->plugin->spec.name;
    per_node[i.plan->name] = n;
  }
  j["nodes"] = per_node;
  if (with_timing) {
    j["real_time_factor"] = report.real_time_factor;
    j["processing_real_time_factor"] = report.processing_real_time_factor;
    nlohmann::ordered_json t;
    t["wall_s"] = report.wall_seconds;
    t["source_s"] = report.source_seconds;
    const double input_seconds = utime_to_seconds(report.last_utime - report.first_utime);
    for (const auto& i : nodes) t["stages"][i.plan->name] = i.metrics->timing_json(input_seconds);
    j["timing"] = t;
  }
  io::write_file_atomic(file, io::json_text(j) + "\n");
}

}  // namespace

RunReport run_pipeline(const PipelinePlan& plan, const RunOptions& options) {
  RunReport report;
  const std::string transport = options.transport.empty() ? plan.config.transport : options.transport;
  report.output_dir = options.output_dir.empty() ? fs::path(plan.config.output_dir) : options.output_dir;
  fs::create_directories(report.output_dir);

  Bus bus(transport, plan.config.file.string() + ": transport");
  int64_t now_utime = 0;
  if (!options.record_path.empty()) bus.record(options.record_path, [&] { return now_utime; });

  std::vector<Instance> nodes;
  const std::string label = run_label(plan);
  for (const auto& np : plan.nodes) {
    if (!options.only.empty() && !options.only.count(np.name)) continue;
    Instance inst;
    inst.plan = &np;
    inst.metrics = std::make_unique<NodeMetrics>(np.name);
    inst.context = std::make_unique<NodeContext>(
        np.name, np.plugin->spec, np.params, np.wiring, bus, plan.robot,
        derive_seed(plan.config.seed, np.name.c_str()), report.output_dir, *inst.metrics);
    inst.context->set_run_label(label);
    if (np.own_thread) inst.context->run_on_own_thread();
    inst.node = np.plugin->factory(*inst.context);
    inst.source = dynamic_cast<SourceNode*>(inst.node.get());
    nodes.push_back(std::move(inst));
  }

  // Sinks flush in finish(); a node's last messages reach the nodes after
  // it. A node that cannot write its outputs (a full disk) does not stop the
  // others writing theirs; the first such error is the run's.
  std::exception_ptr failure;
  const auto finish_node = [&](const std::string& name) {
    for (auto& i : nodes)
      if (i.plan->name == name && !i.finished) {
        i.finished = true;
        // What a node's own thread had left, then the node's outputs, even
        // when a handler there failed.
        try {
          i.context->drain_own_thread();
        } catch (const std::exception&) {
          if (!failure) failure = std::current_exception();
        }
        try {
          i.node->finish();
        } catch (const std::exception&) {
          if (!failure) failure = std::current_exception();
        }
      }
  };

  // A node on a thread of its own publishes nothing: its finish() (an
  // OctoMap's is dear) may run there, beside the finish of the nodes after
  // it, once every node that sends it messages has finished. Its outputs
  // are its own and the same bytes. A handler's failure still leaves it its
  // finish(), on this thread at the end.
  const auto finish_ready_beside = [&] {
    for (auto& i : nodes) {
      if (i.finished || i.source || !inputs_finished(i, nodes)) continue;
      auto ran = std::make_shared<std::atomic<bool>>(false);
      Node* node = i.node.get();
      try {
        if (!i.context->post_to_own_thread([node, ran] {
              node->finish();
              *ran = true;
            }))
          continue;
      } catch (const std::exception&) {
        if (!failure) failure = std::current_exception();
      }
      i.finished = true;
      i.finished_beside = ran;
    }
  };
  const auto wait_beside = [&] {
    for (auto& i : nodes) {
      if (!i.finished_beside) continue;
      try {
        i.context->drain_own_thread();
      } catch (const std::exception&) {
        if (!failure) failure = std::current_exception();
      }
      if (*i.finished_beside) continue;
      try {
        i.node->finish();
      } catch (const std::exception&) {
        if (!failure) failure = std::current_exception();
      }
    }
  };

  std::unique_ptr<SplitCoordinator> split;
  const bool partial = nodes.size() < plan.nodes.size();
  if (partial) {
    if (bus.in_process())
      throw InputError(SourceLocation{"command line", 0, 0, "--only"},
                       "running part of a pipeline needs a network transport (udpm:// or tcpq://), "
                       "not " + transport);
    split = std::make_unique<SplitCoordinator>(bus, plan, nodes, options.peer_timeout_s,
                                               [&](const std::string& name) { finish_node(name); });
  }

  const auto t0 = Clock::now();
  std::optional<ProgressMeter> meter;
  if (options.progress) meter.emplace(Console::standard_error(), "wallslam");
  bool peers_lost = false;
  StepWatchdog watchdog(options.watchdog_s, [](const std::string& m) {
    Console::standard_error().message("wallslam: warning: " + m);
  });
  if (split && !split->driver()) {
    try {
      split->serve();
      if (!split->driver_reason().empty())
        throw std::runtime_error("the source process ended the run early: " + split->driver_reason());
    } catch (const std::runtime_error&) {
      // The driver has gone, or ended early: write what this side has, and
      // fail.
      failure = std::current_exception();
    }
  } else {
    if (split) split->wait_for_peers();
    bus.drain();
    int64_t when = 0;
    try {
    while (!interrupt_flag()) {
      SourceNode* src = earliest_source(nodes, &when);
      if (!src) break;
      if (report.source_steps == 0) report.first_utime = when;
      if (options.max_input_seconds > 0 &&
          utime_to_seconds(when - report.first_utime) > options.max_input_seconds) {
        report.stopped_at_max_input = true;
        break;
      }
      now_utime = when;
      report.last_utime = std::max(report.last_utime, when);
      watchdog.begin(report.source_steps, utime_to_seconds(when - report.first_utime));
      for (auto& i : nodes)
        if (i.source == src) {
          ScopedStageTimer timer(*i.metrics);
          src->step();
        }
      if (split) split->sync();
      else bus.drain();
      watchdog.end();
      ++report.source_steps;
      if (meter && meter->due(seconds_since(t0))) meter->update(run_progress(nodes, report, now_utime, t0));
    }
    } catch (const InputError&) {
      // Bad input in the middle of a run: keep what was produced so far.
      failure = std::current_exception();
    } catch (const std::runtime_error&) {
      if (!split) throw;
      // A peer died or messages were lost: this side writes what it has.
      failure = std::current_exception();
      peers_lost = true;
    }
  }
  report.interrupted = interrupt_flag();

  // The finish phase in pipeline order, each node's last messages settled
  // before the next finishes: across the processes of a split run too.
  for (const auto& np : plan.nodes) {
    const bool drive_finish = split && split->driver() && !peers_lost;
    try {
      if (drive_finish && split->remote(np.name)) {
        split->finish_remote(np.name);
        continue;
      }
      finish_node(np.name);
      if (drive_finish) split->sync();
      else bus.drain();
      if (!split) finish_ready_beside();
    } catch (const std::exception&) {
      if (!failure) failure = std::current_exception();
      if (split) peers_lost = true;
    }
  }
  wait_beside();
  if (split && split->driver()) {
    std::string reason = interrupt_flag() ? "interrupted" : "";
    if (failure) {
      try {
        std::rethrow_exception(failure);
      } catch (const std::exception& e) {
        reason = e.what();
      }
    }
    split->end_of_stream(reason);
  }
  report.slow_steps = watchdog.reported();
  report.wall_seconds = seconds_since(t0);
  if (meter) meter->finish(run_progress(nodes, report, report.last_utime, t0));
  const double duration = utime_to_seconds(report.last_utime - report.first_utime);
  report.real_time_factor = duration / std::max(1e-9, report.wall_seconds);
  for (const auto& i : nodes)
    if (i.source) report.source_seconds += i.metrics->total_stage_seconds();
  report.processing_real_time_factor = duration / std::max(1e-9, report.wall_seconds - report.source_seconds);
  for (const auto& i : nodes)
    for (const auto& [kind, n] : i.metrics->fault_counts()) report.total_faults += n;
  report.fault_summary = summarize_faults(nodes);
  report.failures = run_failures(nodes, report, options.strict);
  if (options.write_metrics) {
    // Each process of a split run writes its own file.
    std::vector<std::string> names(options.only.begin(), options.only.end());
    const std::string file = names.empty() ? "metrics.json" : "metrics." + join(names, "+") + ".json";
    std::string error;
    if (failure) {
      try {
        std::rethrow_exception(failure);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    write_metrics(report.output_dir / file, plan, nodes, report, options.timing_in_metrics, error);
  }
  if (failure) std::rethrow_exception(failure);
  return report;
}

}  // namespace wallslam::core
