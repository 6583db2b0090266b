#pragma once
// The subcommands of the wallslam CLI. Each adds itself to the CLI11 app and
// returns the function that runs it once the command line is parsed.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace wallslam::app {

// Exit codes shared by every command.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;     // bad input file, failed run
constexpr int kExitUsage = 2;       // bad command line
constexpr int kExitInterrupted = 130;

using CommandFn = std::function<int()>;

CommandFn add_run_command(CLI::App& app);
CommandFn add_plugins_command(CLI::App& app);
CommandFn add_simulate_command(CLI::App& app);
CommandFn add_eval_command(CLI::App& app);
CommandFn add_batch_command(CLI::App& app);
CommandFn add_import_carmen_command(CLI::App& app);
CommandFn add_report_command(CLI::App& app);

// Prints "wallslam: error: <one line>" to stderr.
void print_error(const std::string& message);

}  // namespace wallslam::app
