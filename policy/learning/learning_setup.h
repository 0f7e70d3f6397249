#pragma once
// What learning needs for one task, read once from its assets: the natural-pose basis, the
// controller and objective settings of a rollout, and the optimiser's settings.

#include "engine/assets.h"
#include "policy/core/pose_basis.h"
#include "policy/core/rollout.h"
#include "policy/learning/cycle_optimizer.h"

namespace fg {

/// Per-task learning configuration.
struct LearningSetup {
  PoseBasis basis;
  RolloutSettings rollout;
  OptimizerParams optimizer;
  /// The cold-start action: projections of the optimizer's initial poses.
  ActionVector initial_action = ActionVector::Zero();
  /// The task's start pose in all three phases: a cycle that only cradles the object.
  GaitPoses cradle;
};

struct TaskSections;

/// Builds the setup from loaded assets and the task's sections as loaded with them
/// (policy/task_sections.h); throws AssetError for a bad optimizer.initial_poses name.
LearningSetup make_learning_setup(const Assets& assets, const TaskSections& sections);
/// As above, reading the task file's sections first (for callers that hold only the assets);
/// throws AssetError for a bad section.
LearningSetup make_learning_setup(const Assets& assets);

}  // namespace fg
