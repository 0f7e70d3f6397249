#include "app/cli/policy_option.h"

#include <CLI/CLI.hpp>

namespace fg::cli {

void add_refine_options(CLI::App& cmd, RefineOptions& options) {
  cmd.add_option("--refine", options.generations,
                 "Refine the policy's action for each cycle with at most this many CMA-ES "
                 "generations, planned while the cycle before it runs (0: replay the policy's "
                 "action; default: the task's \"refine\" section, 0 for a task without one)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--refine-lambda", options.lambda, "Candidates per refining generation")
      ->check(CLI::Range(4, 10000));
  cmd.add_option("--refine-sigma", options.sigma, "Step size of the refining search")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--refine-rate", options.rollouts_per_second,
                 "Planner budget: rollouts per simulated second of the cycle being executed "
                 "(0: the whole search every cycle; default: the task's)")
      ->check(CLI::Range(0.0, 1e7));
  cmd.add_option("--refine-neighbours", options.neighbours,
                 "Also try the stored actions of this many nearest states as they are (default: "
                 "the task's)")
      ->check(CLI::Range(0, 1000));
  cmd.add_option("--refine-seed", options.seed, "Seed of the refining searches")
      ->capture_default_str();
}

RefineParams resolve_refine(const RefineOptions& options, const RefineParams& task) {
  RefineParams p = task;
  if (options.generations) p.generations = *options.generations;
  if (options.lambda) p.lambda = *options.lambda;
  if (options.sigma) p.sigma = *options.sigma;
  if (options.rollouts_per_second) p.rollouts_per_second = *options.rollouts_per_second;
  if (options.neighbours) p.neighbours = *options.neighbours;
  // --refine 0 replays the stored actions: nothing is tried.
  if (options.generations && *options.generations == 0 && !options.neighbours) p.neighbours = 0;
  p.seed = options.seed;
  return p;
}

nlohmann::json refine_json(const RefineParams& p) {
  return {{"generations", p.generations},
          {"lambda", p.lambda},
          {"sigma", p.sigma},
          {"rollouts_per_second", p.rollouts_per_second},
          {"neighbours", p.neighbours},
          {"seed", p.seed}};
}

nlohmann::json planner_json(const PlannerStats& s) {
  return {{"cycles", s.cycles},       {"planned", s.planned},   {"stored_better", s.stored_better},
          {"fell_back", s.fell_back}, {"restarts", s.restarts}, {"rollouts", s.rollouts}};
}

}  // namespace fg::cli
