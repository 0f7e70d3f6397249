#pragma once
// A saved cycle (`optimize --save`, `run --action`): the 24 coefficients and the three 20-D
// poses they decode to, with the task and goal it was optimised for. The poses are what is
// replayed, so a file stays meaningful if poses.json (and hence the basis) changes.

#include <string>

#include <nlohmann/json.hpp>

#include "engine/gait_controller.h"
#include "engine/hand_model.h"
#include "policy/core/pose_basis.h"

namespace fg {

/// Contents of an action file.
struct ActionFile {
  std::string task;
  ActionVector coefficients = ActionVector::Zero();
  GaitPoses poses;
  /// Free-form record of how it was made (goal, objective, seed), written as is.
  nlohmann::json provenance = nlohmann::json::object();
};

/// Writes the file atomically; throws std::runtime_error naming the path.
void save_action_file(const std::string& path, const ActionFile& a);

/// Reads and validates a file (format, task name, sizes, finite values, joint limits);
/// throws AssetError naming the file and field.
ActionFile load_action_file(const std::string& path, const HandModel& hand,
                            const std::string& expected_task);

}  // namespace fg
