#pragma once
// Goal options shared by run, optimize and view.

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "engine/goal_text.h"

namespace fg::cli {

/// Raw goal options as given on the command line (resolved by GoalText::resolve).
struct GoalOptions : GoalText {
  /// Registers --goal, --goal-quat, --goal-pos and --goal-face on `cmd`.
  void add_to(CLI::App& cmd);
};

}  // namespace fg::cli
