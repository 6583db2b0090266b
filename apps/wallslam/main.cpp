// wallslam: one CLI for running pipelines, simulating, evaluating and batch runs.

#include <iostream>
#include <map>

#include "commands.hpp"
#include "wallslam/error.hpp"
#include "wallslam/pipeline.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::app {

void print_error(const std::string& message) {
  // One line per problem; multi-line messages are several problems.
  std::cerr << "wallslam: error: " << wallslam::core::printable(message) << "\n";
}

}  // namespace wallslam::app

int main(int argc, char** argv) {
  using namespace wallslam::app;
  CLI::App app{"wallslam: wall-feature SLAM with a compressed EKF, and autonomous exploration"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  std::map<CLI::App*, CommandFn> commands;
  auto add = [&](CommandFn (*adder)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    CommandFn fn = adder(app);
    auto subs = app.get_subcommands({});
    if (subs.size() > before) commands[subs.back()] = fn;
  };
  add(add_run_command);
  add(add_plugins_command);
  add(add_simulate_command);
  add(add_eval_command);
  add(add_batch_command);
  add(add_import_carmen_command);
  add(add_report_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    // Subcommand help requests arrive here too.
    if (e.get_exit_code() == 0) {
      app.exit(e);
      return kExitOk;
    }
    std::string msg = e.what();
    if (msg.empty()) msg = "bad command line";
    print_error(msg + " (see wallslam --help)");
    return kExitUsage;
  }
  for (auto* sub : app.get_subcommands()) {
    auto it = commands.find(sub);
    if (it == commands.end()) continue;
    try {
      return it->second();
    } catch (const wallslam::core::PipelineErrors& e) {
      for (const auto& err : e.errors()) print_error(err.what());
      return kExitFailure;
    } catch (const wallslam::core::InputError& e) {
      print_error(e.what());
      return kExitFailure;
    } catch (const std::exception& e) {
      print_error(e.what());
      return kExitFailure;
    }
  }
  return kExitUsage;
}
