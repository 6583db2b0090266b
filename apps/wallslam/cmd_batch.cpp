// wallslam batch PIPELINE INPUT... --out DIR: one run per input (and seed),
// each in its own process, then DIR/summary.csv with a row per run.

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "run_evaluation.hpp"
#include "summary_table.hpp"
#include "wallslam/io/atomic_file.hpp"
#include "wallslam/progress.hpp"
#include "wallslam/registry.hpp"
#include "wallslam/strings.hpp"

extern char** environ;

namespace wallslam::app {

namespace fs = std::filesystem;

namespace {

struct BatchArgs {
  std::string pipeline;
  std::vector<std::string> inputs;
  std::string out;
  std::string seeds;
  int jobs = 1;
  std::vector<std::string> sets, vars, eval_est;
  std::string align = "se2";
  bool dry_run = false, quiet = false;
  std::string shard;  // "K/N": the K-th of N disjoint slices of the runs
};

struct Job {
  std::string name, input;
  long long seed = -1;
  std::vector<std::string> argv;
  std::string input_error;  // why the run cannot start (its row says so)
  std::size_t plan_index = 0;  // place in the whole batch (the same in every shard)
  fs::path dir;
  pid_t pid = 0;
  int exit_code = -1;
  double wall_s = 0;
  std::chrono::steady_clock::time_point start;
};

std::vector<long long> parse_seeds(const std::string& spec) {
  std::vector<long long> seeds;
  if (spec.empty()) return seeds;
  for (const auto& part : core::split(spec, ',')) {
    const auto dash = part.find('-');
    try {
      if (dash == std::string::npos) {
        seeds.push_back(std::stoll(part));
      } else {
        const long long a = std::stoll(part.substr(0, dash)), b = std::stoll(part.substr(dash + 1));
        if (b < a || b - a > 100000) throw std::invalid_argument("range");
        for (long long s = a; s <= b; ++s) seeds.push_back(s);
      }
    } catch (const std::exception&) {
      throw core::InputError(core::SourceLocation("command line", 0, 0, "--seeds " + spec),
                             "expected seeds like 1-50 or 1,4,9");
    }
  }
  return seeds;
}

// What an input binds: a rawlog sets RAWLOG; a world file sets WORLD (and
// ROUTE, if WORLD_route.yaml lies next to it).
// Nullopt for an input that is not there.
std::optional<std::vector<std::string>> bind_input(const std::string& input) {
  const fs::path p(input);
  std::error_code ec;
  if (!fs::exists(p, ec)) return std::nullopt;
  const std::string ext = p.extension().string();
  const std::string abs = fs::absolute(p).string();
  if (ext == ".yaml" || ext == ".yml") {
    std::vector<std::string> vars = {"WORLD=" + abs};
    const fs::path route = p.parent_path() / (p.stem().string() + "_route.yaml");
    if (fs::exists(route, ec)) vars.push_back("ROUTE=" + fs::absolute(route).string());
    return vars;
  }
  return std::vector<std::string>{"RAWLOG=" + abs};
}

std::vector<Job> plan_jobs(const BatchArgs& a) {
  const std::vector<long long> seeds = parse_seeds(a.seeds);
  std::vector<std::string> inputs = a.inputs;
  if (inputs.empty() && seeds.empty())
    throw core::InputError(core::SourceLocation("command line"), "give inputs (rawlogs or world files) and/or --seeds");
  const std::string cli = (core::executable_dir() / "wallslam").string();
  std::vector<Job> jobs;
  std::set<std::string> names;
  auto add = [&](const std::string& input, long long seed) {
    Job j;
    j.input = input;
    j.seed = seed;
    std::string name = input.empty() ? "seed" : fs::path(input).stem().string();
    if (seed >= 0) name += input.empty() ? std::to_string(seed) : "_s" + std::to_string(seed);
    for (int k = 2; names.count(name); ++k) name += "_" + std::to_string(k);
    names.insert(name);
    j.name = name;
    j.plan_index = jobs.size();
    j.dir = fs::path(a.out) / name;
    j.argv = {cli, "run", a.pipeline, "--out", j.dir.string(), "-q"};
    if (!input.empty()) {
      const auto vars = bind_input(input);
      if (!vars) j.input_error = "no such input file '" + input + "'";
      for (const auto& v : vars.value_or(std::vector<std::string>{})) j.argv.insert(j.argv.end(), {"--var", v});
    }
    for (const auto& v : a.vars) j.argv.insert(j.argv.end(), {"--var", v});
    for (const auto& s : a.sets) j.argv.insert(j.argv.end(), {"--set", s});
    if (seed >= 0) j.argv.insert(j.argv.end(), {"--set", "seed=" + std::to_string(seed)});
    jobs.push_back(std::move(j));
  };
  if (inputs.empty())
    for (long long s : seeds) add("", s);
  for (const auto& in : inputs) {
    if (seeds.empty()) add(in, -1);
    for (long long s : seeds) add(in, s);
  }
  return jobs;
}

// "K/N" (1 <= K <= N): the runs whose place in the whole plan is K-1 modulo
// N, so that N slices run on N machines cover the batch once.
std::vector<Job> shard_of(std::vector<Job> jobs, const std::string& spec) {
  if (spec.empty()) return jobs;
  const auto slash = spec.find('/');
  long long k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    k = std::stoll(spec.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("k");
    const std::string rest = spec.substr(slash + 1);
    n = std::stoll(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("n");
  } catch (const std::exception&) {
    n = 0;
  }
  if (n < 1 || k < 1 || k > n)
    throw core::InputError(core::SourceLocation("command line", 0, 0, "--shard " + spec),
                           "expected K/N with 1 <= K <= N, e.g. 2/8");
  std::vector<Job> slice;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (static_cast<long long>(i % static_cast<std::size_t>(n)) == k - 1) slice.push_back(std::move(jobs[i]));
  return slice;
}

void start(Job& j) {
  fs::create_directories(j.dir);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (j.dir / "log.txt").string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (auto& s : j.argv) argv.push_back(s.data());
  argv.push_back(nullptr);
  j.start = std::chrono::steady_clock::now();
  if (posix_spawn(&j.pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
    j.pid = 0;
    j.exit_code = 127;
  }
  posix_spawn_file_actions_destroy(&actions);
}

// One line per finished run off a terminal (a log file, a job array's
// output); on a terminal one line redrawn in place.
core::ProgressSample batch_progress(std::size_t done, std::size_t total, std::size_t failed, double elapsed) {
  core::ProgressSample p;
  p.elapsed_s = elapsed;
  p.fraction = total ? double(done) / double(total) : 1.0;
  p.count = done;
  p.unit = "of " + std::to_string(total) + " runs";
  if (failed) p.extra = std::to_string(failed) + " failed";
  return p;
}

std::string last_error_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find("error") != std::string::npos) last = line;
  return last;
}

int run(const BatchArgs& a) {
  std::vector<Job> jobs = shard_of(plan_jobs(a), a.shard);
  if (a.dry_run) {
    for (const auto& j : jobs) std::cout << core::join(j.argv, " ") << "\n";
    return kExitOk;
  }
  fs::create_directories(a.out);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t next = 0, done = 0, failed = 0;
  std::map<pid_t, std::size_t> running;
  core::Console& console = core::Console::standard_error();
  console.set_quiet(a.quiet);
  core::ProgressOptions every_run;
  every_run.milestone = jobs.empty() ? 1.0 : 1.0 / double(jobs.size());
  core::ProgressMeter meter(console, "wallslam batch", every_run);
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const auto show = [&] { meter.update(batch_progress(done, jobs.size(), failed, elapsed())); };
  show();
  while (done < jobs.size()) {
    while (running.size() < static_cast<std::size_t>(a.jobs) && next < jobs.size()) {
      Job& j = jobs[next++];
      if (!j.input_error.empty()) {
        console.message("wallslam batch: " + j.name + ": " + j.input_error);
        ++done, ++failed;
        show();
        continue;
      }
      start(j);
      if (j.pid) running[j.pid] = static_cast<std::size_t>(&j - jobs.data());
      else ++done, ++failed;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid <= 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    Job& j = jobs[it->second];
    j.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    j.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - j.start).count();
    running.erase(it);
    ++done;
    if (j.exit_code != 0) ++failed;
    show();
  }
  meter.finish(batch_progress(done, jobs.size(), failed, elapsed()));

  // One row per run: its status, what metrics.json counted, and the evaluation.
  SummaryTable table;
  table.columns = {"job", "run", "input", "seed", "status", "wall_s"};
  for (const auto& j : jobs) {
    std::map<std::string, std::string> row;
    row["job"] = std::to_string(j.plan_index);
    row["run"] = j.name;
    row["input"] = j.input;
    row["seed"] = j.seed >= 0 ? std::to_string(j.seed) : "";
    row["wall_s"] = std::to_string(j.wall_s);
    if (!j.input_error.empty()) {
      row["status"] = "failed: " + j.input_error;
      table.rows.push_back(std::move(row));
      continue;
    }
    row["status"] = j.exit_code == 0 ? "ok" : "failed (exit " + std::to_string(j.exit_code) + "): " + last_error_line(j.dir / "log.txt");
    for (const auto& [k, v] : summarize_run(j.dir, a.eval_est, a.align)) {
      row[k] = v;
      table.add_column(k);
    }
    table.rows.push_back(std::move(row));
  }
  const std::string csv = table.to_csv();
  core::io::write_file_atomic(fs::path(a.out) / "summary.csv", csv);
  if (!a.quiet)
    std::cerr << "wallslam: " << jobs.size() - failed << " of " << jobs.size() << " runs ok; summary in "
              << (fs::path(a.out) / "summary.csv").string() << "\n";
  return failed ? kExitFailure : kExitOk;
}

}  // namespace

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

int merge(const MergeArgs& m) {
  std::vector<fs::path> files;
  for (const auto& d : m.dirs) files.push_back(fs::path(d) / "summary.csv");
  const SummaryTable t = merge_summaries(files);
  fs::create_directories(m.out);
  core::io::write_file_atomic(fs::path(m.out) / "summary.csv", t.to_csv());
  std::cerr << "wallslam: " << t.rows.size() << " runs from " << files.size() << " slices; summary in "
            << (fs::path(m.out) / "summary.csv").string() << "\n";
  return kExitOk;
}

CommandFn add_batch_command(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  auto merge_args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand("batch", "Run a pipeline once per input (rawlog or world) and seed; summary.csv");
  CLI::App* merge_cmd = cmd->add_subcommand("merge", "One summary.csv from the slices of a sharded batch (--shard)");
  merge_cmd->add_option("dirs", merge_args->dirs, "The slices' output folders")->required()->check(CLI::ExistingDirectory);
  merge_cmd->add_option("--out,-o", merge_args->out, "Output folder of the merged summary.csv")->required();
  // Not required here, so that `batch merge` needs neither; run() asks.
  cmd->add_option("pipeline", args->pipeline, "Pipeline YAML file")->check(CLI::ExistingFile);
  cmd->add_option("inputs", args->inputs, "Rawlogs (bound to ${RAWLOG}) or world files (${WORLD}, ${ROUTE})");
  cmd->add_option("--out,-o", args->out, "Output folder: DIR/<run>/ and DIR/summary.csv");
  cmd->add_option("--seeds", args->seeds, "Seeds to run each input with, e.g. 1-50 or 1,3,7");
  cmd->add_option("-j,--jobs", args->jobs, "Runs at once")->check(CLI::Range(1, 64));
  cmd->add_option("--set", args->sets, "Override for every run (as in `wallslam run`)");
  cmd->add_option("--var", args->vars, "Variable for every run (as in `wallslam run`)");
  cmd->add_option("--eval-est", args->eval_est,
                  "Trajectory file(s) in each run to evaluate against ground_truth.tum (default trajectory.tum)");
  cmd->add_option("--align", args->align, "Alignment of the evaluation: none, first or se2")
      ->check(CLI::IsMember({"none", "first", "se2"}));
  cmd->add_flag("--dry-run", args->dry_run, "Print the runs' command lines and exit");
  cmd->add_option("--shard", args->shard,
                  "K/N: only the K-th of N disjoint slices of the runs (Slurm job arrays, indexed jobs, GNU parallel)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress or summary line on stderr");
  return [args, merge_args, merge_cmd] {
    if (merge_cmd->parsed()) return merge(*merge_args);
    if (args->pipeline.empty() || args->out.empty())
      throw core::InputError(core::SourceLocation("command line"), "expected a pipeline and --out DIR (or `batch merge`)");
    return run(*args);
  };
}

}  // namespace wallslam::app
