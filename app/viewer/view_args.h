#pragma once
// Command-line values of `fingergait view` checked against the loaded task: the goal options
// and the --policy file. Same rules and messages as the CLI's goal_options and policy_option;
// written here because the viewer does not link the CLI library.

#include <optional>
#include <string>
#include <vector>

#include "engine/assets.h"
#include "engine/task.h"
#include "policy/policy_file.h"

namespace fg::viewer {

/// --goal, --goal-quat and --goal-pos as given.
struct GoalArgs {
  std::optional<double> angle;
  std::string quat;
  std::string pos;

  /// True when any goal option was given.
  bool given() const { return angle.has_value() || !quat.empty() || !pos.empty(); }
  /// The task the options are for ("knob" for --goal, "ball" for --goal-quat/--goal-pos), or
  /// "" when none was given.
  std::string implied_task() const;
};

/// Parses "a,b,c" into exactly n finite numbers; throws std::invalid_argument naming `option`.
std::vector<double> parse_numbers(const std::string& text, size_t n, const std::string& option);

/// The goal `args` describe for `task` (the task's default when none was given), checked
/// against the task's range; throws std::invalid_argument with a one-line reason.
Goal resolve_goal(const GoalArgs& args, const Task& task);

/// Loads `path`, or the shipped policy when empty; throws AssetError with a hint to train.
PolicyFile load_view_policy(const std::string& path, const Assets& assets);

}  // namespace fg::viewer
