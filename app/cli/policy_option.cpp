#include "app/cli/policy_option.h"

#include <filesystem>

#include <CLI/CLI.hpp>

#include "engine/asset_error.h"

namespace fg::cli {

PolicyFile load_policy_option(const std::string& path, const Assets& assets) {
  const std::string file = path.empty() ? shipped_policy_path(assets) : path;
  if (path.empty() && !std::filesystem::exists(file)) {
    throw AssetError(file, "",
                     "no shipped policy for task " + assets.task->name() +
                         "; train one with `fingergait train --task " + assets.task->name() +
                         " --out " + file + "`");
  }
  return load_policy_file(file, assets);
}

void add_refine_options(CLI::App& cmd, RefineParams& params) {
  cmd.add_option("--refine", params.generations,
                 "Refine the policy's action each cycle with this many CMA-ES generations from "
                 "the exact state (0: replay the policy's action)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd.add_option("--refine-lambda", params.lambda, "Candidates per refining generation")
      ->check(CLI::Range(4, 10000))
      ->capture_default_str();
  cmd.add_option("--refine-sigma", params.sigma, "Step size of the refining search")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd.add_option("--refine-seed", params.seed, "Seed of the refining searches")
      ->capture_default_str();
}

}  // namespace fg::cli
