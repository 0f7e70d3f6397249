#pragma once
// The --refine options of run and eval (the pipelined planner's search) and their JSON reports.
// --policy is loaded with load_policy_or_shipped (policy/formats/policy_file.h).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "policy/acting/cycle_planner.h"
#include "policy/acting/online_refinement.h"
#include "policy/formats/policy_file.h"

namespace CLI {
class App;
}

namespace fg::cli {

/// What --refine, --refine-lambda, --refine-sigma, --refine-rate and --refine-seed gave (unset:
/// the task's).
struct RefineOptions {
  std::optional<int> generations;
  std::optional<int> lambda;
  std::optional<double> sigma;
  std::optional<double> rollouts_per_second;
  std::optional<int> neighbours;
  uint64_t seed = 1;
};

/// Adds the --refine options to `cmd`, writing into `options`.
void add_refine_options(CLI::App& cmd, RefineOptions& options);

/// The task's "refine" section (`task`, as loaded with the assets) with the given options
/// applied over it.
RefineParams resolve_refine(const RefineOptions& options, const RefineParams& task);

/// {"generations", "lambda", "sigma", "rollouts_per_second", "seed"}: what a JSON report says
/// refinement used.
nlohmann::json refine_json(const RefineParams& p);

/// {"cycles", "planned", "stored_better", "fell_back", "restarts", "rollouts"} summed.
nlohmann::json planner_json(const PlannerStats& s);

}  // namespace fg::cli
