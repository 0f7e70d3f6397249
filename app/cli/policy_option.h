#pragma once
// The --policy option of run, eval and view: a given file, or the task's shipped policy; and
// the --refine options of run and eval (online refinement of the policy's actions).

#include <string>

#include "policy/online_refinement.h"
#include "policy/policy_file.h"

namespace CLI {
class App;
}

namespace fg::cli {

/// Loads `path`, or the shipped policy when empty; throws AssetError with a hint to train.
PolicyFile load_policy_option(const std::string& path, const Assets& assets);

/// Adds --refine, --refine-lambda, --refine-sigma and --refine-seed, writing into `params`.
void add_refine_options(CLI::App& cmd, RefineParams& params);

}  // namespace fg::cli
