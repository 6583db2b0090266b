#pragma once
// Executes a validated pipeline.
//
// One process (memq://): nodes are created in pipeline order; then, until
// every source is exhausted, the source with the earliest next emission is
// stepped and the bus drained, so every message is handled before the next
// source step. At the end each node's finish() runs (and the bus is drained
// after each), then metrics.json is written.
//
// Split runs (udpm://, tcpq://, `--only`): each process runs its subset of
// nodes. Processes announce themselves (READY) on the control channel; the
// process that runs the sources waits until every node of the pipeline is
// accounted for, then steps its sources in lockstep: after each step it sends
// SYNC rounds, each ACKed at once by every peer with its counts of data
// messages sent and received, until every process has received all that
// anyone sent. The finish phase runs node by node in pipeline order (FINISH
// to the process that runs a node, then the same settling), so a node's last
// messages reach the nodes after it as in one process. At the end it sends
// EOS, with the reason if the run ended early; a peer that stops answering,
// or a driver that falls silent, ends the others' runs with their outputs
// written and a message.

#include <atomic>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "wallslam/pipeline.hpp"

namespace wallslam::core {

struct RunOptions {
  std::set<std::string> only;          // empty: every node
  std::string transport;               // overrides the pipeline's, if set
  std::filesystem::path output_dir;    // overrides the pipeline's, if set
  std::string record_path;             // LCM event log of every channel, if set
  bool write_metrics = true;
  bool timing_in_metrics = true;       // false: metrics.json is reproducible byte for byte
  double peer_timeout_s = 10;          // split runs: how long to wait for peers (to start, to answer)
  bool progress = false;               // show progress on stderr (see progress.hpp)
  bool strict = false;                 // any fault fails the run
  double max_input_seconds = 0;        // > 0: stop once the input has run this long
  double watchdog_s = 0;               // > 0: warn when a step has not returned for this long
};

struct RunReport {
  std::filesystem::path output_dir;
  int64_t first_utime = 0;
  int64_t last_utime = 0;
  double wall_seconds = 0;
  double real_time_factor = 0;
  // Time in the sources' own steps (reading a log, or simulating the robot
  // and its sensors), and the real-time factor of everything else: what the
  // processing would keep up with on a robot, where the sensors come free.
  double source_seconds = 0;
  double processing_real_time_factor = 0;
  uint64_t source_steps = 0;
  bool interrupted = false;
  bool stopped_at_max_input = false;   // RunOptions::max_input_seconds reached
  int64_t total_faults = 0;
  uint64_t slow_steps = 0;             // steps the watchdog reported
  // Why the run's outputs cannot be trusted (a node lost most of an input,
  // a node's own verdict, or any fault under --strict); empty: none.
  std::vector<std::string> failures;
  // One line: every fault kind with its count, most frequent first.
  std::string fault_summary;
};

// Set by SIGINT/SIGTERM; the runner stops stepping sources and finishes.
std::atomic<bool>& interrupt_flag();
void install_interrupt_handlers();

RunReport run_pipeline(const PipelinePlan& plan, const RunOptions& options);

}  // namespace wallslam::core
