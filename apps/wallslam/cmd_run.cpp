// wallslam run PIPELINE.yaml: run one pipeline.

#include <filesystem>
#include <iostream>
#include <set>

#include "commands.hpp"
#include "pipeline_options.hpp"
#include "wallslam/clock.hpp"
#include "wallslam/console.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/runner.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::app {

namespace fs = std::filesystem;

namespace {

struct RunArgs {
  PipelineOptions pipeline;
  std::string out;
  std::string only;
  std::string transport;
  std::string record;
  bool no_timing = false;
  bool quiet = false;
  bool bench = false;
  bool check = false;
  bool strict = false;
  double peer_timeout = 10;
  double max_seconds = 0;
  double watchdog = 30;
};

std::set<std::string> parse_only(const std::string& list, const core::PipelinePlan& plan) {
  std::set<std::string> only;
  if (list.empty()) return only;
  std::vector<std::string> names;
  for (const auto& n : plan.nodes) names.push_back(n.name);
  for (const auto& raw : core::split(list, ',')) {
    const std::string name = core::trim(raw);
    if (name.empty()) continue;
    if (!plan.find(name))
      throw core::InputError(core::SourceLocation("command line", 0, 0, "--only " + list),
                             "no node named '" + name + "'" + core::did_you_mean(name, names));
    only.insert(name);
  }
  return only;
}

void print_bench(const core::RunReport& report) {
  std::cout << "sim_duration_s     " << core::utime_to_seconds(report.last_utime - report.first_utime) << "\n"
            << "wall_s             " << report.wall_seconds << "\n"
            << "real_time_factor   " << report.real_time_factor << "\n"
            << "processing_rtf     " << report.processing_real_time_factor << "  (without the sources' own time)\n"
            << "source_steps       " << report.source_steps << "\n";
}

int run(const RunArgs& a) {
  core::Registry registry = load_registry();
  core::PipelinePlan plan = a.pipeline.load(registry);
  if (a.check) {
    std::cout << "pipeline OK: " << plan.nodes.size() << " nodes\n";
    return kExitOk;
  }
  core::RunOptions options;
  options.only = parse_only(a.only, plan);
  options.transport = a.transport;
  options.output_dir = a.out;
  options.record_path = a.record;
  options.timing_in_metrics = !a.no_timing;
  options.progress = !a.quiet;
  options.peer_timeout_s = a.peer_timeout;
  options.max_input_seconds = a.max_seconds;
  options.watchdog_s = a.watchdog;
  options.strict = a.strict;
  core::Console::standard_error().set_quiet(a.quiet);
  core::install_interrupt_handlers();

  const fs::path out_dir = a.out.empty() ? fs::path(plan.config.output_dir) : fs::path(a.out);
  fs::create_directories(out_dir);
  if (options.only.empty()) core::io::write_file_atomic(out_dir / "pipeline.yaml", plan.config.root.to_yaml());

  const core::RunReport report = core::run_pipeline(plan, options);
  if (a.bench) print_bench(report);
  if (!a.quiet) {
    std::cerr << "wallslam: " << (report.interrupted ? "interrupted; " : "")
              << (report.stopped_at_max_input ? "stopped at --max-seconds; " : "") << report.source_steps
              << " source steps, " << report.total_faults << " faults; outputs in "
              << report.output_dir.string() << "/\n";
    std::cerr << "wallslam: " << report.fault_summary << "\n";
  }
  for (const auto& f : report.failures) print_error(f);
  if (report.interrupted) return kExitInterrupted;
  return report.failures.empty() ? kExitOk : kExitFailure;
}

}  // namespace

CommandFn add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a pipeline");
  args->pipeline.add_to(*cmd);
  cmd->add_option("--out,-o", args->out, "Output folder (default: the pipeline's output_dir)");
  cmd->add_option("--only", args->only, "Run only these nodes (comma-separated); needs udpm:// or tcpq://");
  cmd->add_option("--transport", args->transport, "LCM URL, overriding the pipeline's transport");
  cmd->add_option("--record", args->record, "Write every channel to this LCM log file");
  cmd->add_option("--peer-timeout", args->peer_timeout, "Split runs: seconds to wait for the other processes")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-seconds", args->max_seconds,
                  "Stop after this many seconds of input (log or simulated time); the outputs cover that part")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--watchdog", args->watchdog,
                  "Warn when one step (a source's emission and all it sets off) has not returned for this many "
                  "seconds (0: off)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-timing", args->no_timing, "Leave timing out of metrics.json (byte-reproducible)");
  cmd->add_flag("--quiet,-q", args->quiet,
                "No progress, warnings or summary on stderr (progress is one line redrawn on a terminal, "
                "a plain line every 10% elsewhere)");
  cmd->add_flag("--bench", args->bench, "Print wall time and real-time factor");
  cmd->add_flag("--check", args->check, "Only load and validate the pipeline");
  cmd->add_flag("--strict", args->strict, "Any fault fails the run (non-zero exit; outputs still written)");
  return [args] { return run(*args); };
}

}  // namespace wallslam::app
