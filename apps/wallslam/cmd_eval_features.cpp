// wallslam eval-features WORLD --route ROUTE: the wall extractor against the
// simulator's ground truth, as JSON.

#include <iostream>

#include "commands.hpp"
#include "feature_evaluation.hpp"

namespace wallslam::app {

CommandFn add_eval_features_command(CLI::App& app) {
  auto o = std::make_shared<FeatureEvalOptions>();
  auto prior = std::make_shared<std::string>("none");
  auto world = std::make_shared<std::string>(), route = std::make_shared<std::string>(),
       robot = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("eval-features", "Precision, recall and accuracy of the wall extractor on simulated scans");
  cmd->add_option("world", *world, "World file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--route", *route, "Route to drive")->required()->check(CLI::ExistingFile);
  cmd->add_option("--scans", o->scans, "Stop after this many scans (0: the whole route)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o->seed, "Seed of the simulation");
  cmd->add_option("--prior", *prior, "none, or truth: the true pose and survey walls as the extractor's prior")
      ->check(CLI::IsMember({"none", "truth"}));
  cmd->add_option("--max-range", o->max_range, "Walls counted for recall lie within this range (m)")->check(CLI::PositiveNumber);
  cmd->add_option("--min-wall", o->min_wall, "... and show at least this much of themselves (m)")->check(CLI::PositiveNumber);
  cmd->add_option("--robot", *robot, "Robot file (default: the built-in ARTV2)")->check(CLI::ExistingFile);
  return [=] {
    o->world = *world;
    o->route = *route;
    o->robot = *robot;
    o->truth_prior = *prior == "truth";
    std::cout << evaluate_features(*o).dump(2) << "\n";
    return kExitOk;
  };
}

}  // namespace wallslam::app
