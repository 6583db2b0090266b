// eval_features WORLD --route ROUTE: precision, recall and accuracy of the
// wall extractor (and the end-point detector) against the simulator's
// ground truth, as JSON. A development tool beside the benchmarks: it links
// the simulator and both extractors, which the wallslam CLI does not.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "feature_evaluation.hpp"

int main(int argc, char** argv) {
  using wallslam::bench::FeatureEvalOptions;
  FeatureEvalOptions o;
  std::string prior = "none", world, route, robot;
  CLI::App app{"Precision, recall and accuracy of the wall extractor on simulated scans"};
  app.add_option("world", world, "World file")->required()->check(CLI::ExistingFile);
  app.add_option("--route", route, "Route to drive")->required()->check(CLI::ExistingFile);
  app.add_option("--scans", o.scans, "Stop after this many scans (0: the whole route)")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", o.seed, "Seed of the simulation");
  app.add_option("--prior", prior, "none, or truth: the true pose and survey walls as the extractor's prior")
      ->check(CLI::IsMember({"none", "truth"}));
  app.add_option("--max-range", o.max_range, "Walls counted for recall lie within this range (m)")
      ->check(CLI::PositiveNumber);
  app.add_option("--min-wall", o.min_wall, "... and show at least this much of themselves (m)")
      ->check(CLI::PositiveNumber);
  app.add_option("--robot", robot, "Robot file (default: the built-in ARTV2)")->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  o.world = world;
  o.route = route;
  o.robot = robot;
  o.truth_prior = prior == "truth";
  try {
    std::cout << wallslam::bench::evaluate_features(o).dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "eval_features: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
