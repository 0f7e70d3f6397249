#pragma once
// Goals and number lists as a person types them on a command line (`--goal`, `--goal-quat`,
// `--goal-pos`, `--targets`): parsed and checked against a task with one-line errors naming the
// option. Shared by the CLI and the viewer, neither of which links the other.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/task.h"

namespace fg {

/// Parses "a,b,c" into exactly n finite numbers; throws std::invalid_argument naming `option`.
std::vector<double> parse_number_list(const std::string& text, size_t n, const std::string& option);

/// --goal, --goal-quat, --goal-pos and --goal-face as given.
struct GoalText {
  std::optional<double> angle;
  std::string quat;
  std::string pos;
  std::optional<int> face;

  /// True when any goal option was given.
  bool given() const {
    return angle.has_value() || !quat.empty() || !pos.empty() || face.has_value();
  }
  /// The task the options are for (the first registered task with an angle goal for --goal,
  /// with faces for --goal-face, with a pose goal for --goal-quat/--goal-pos), or "" when none
  /// was given.
  std::string implied_task() const;
  /// The goal these options describe for `task`: explicit (an explicit pose goal leaves the part
  /// not given at the start: identity, zero; --goal-face gives the orientation that shows the
  /// face, Task::face_goal), else drawn from the task's range with
  /// `random_seed` when given, else the task's default. Checked against the range; throws
  /// std::invalid_argument with a one-line reason.
  Goal resolve(const Task& task, std::optional<uint64_t> random_seed = std::nullopt) const;
};

/// The help of --goal, --goal-quat, --goal-pos and --goal-face, naming the registered tasks
/// each applies to.
struct GoalOptionHelp {
  std::string angle;
  std::string quat;
  std::string pos;
  std::string face;
};

/// The goal options' help, the same for the CLI and the viewer.
GoalOptionHelp goal_option_help();

}  // namespace fg
