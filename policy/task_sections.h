#pragma once
// Every section of a task file, read and range-checked together, so that a bad section is
// reported by every command as it starts (not only by the command that happens to read it):
// the CLI's and the viewer's asset loading call load_task_sections once and keep the result
// (app/cli/cli_util.h CliAssets, app/viewer/session/session.h Session::sections()), which is where
// their commands take every setting from.

#include <optional>

#include "engine/gait_controller.h"
#include "engine/perturbation.h"
#include "engine/task_config.h"
#include "policy/acting/cycle_library.h"
#include "policy/acting/online_refinement.h"
#include "policy/core/objective.h"
#include "policy/learning/aggregation.h"
#include "policy/learning/cycle_optimizer.h"
#include "policy/learning/value_iteration.h"
#include "policy/measuring/evaluation.h"

namespace fg {

/// The typed sections of one task file.
struct TaskSections {
  ControllerParams controller;
  PerturbParams perturb;
  ObjectiveParams objective;
  OptimizerParams optimizer;
  LearningParams learning;
  EvalParams eval;
  /// Defaults when the file has no "refine" section.
  RefineParams refine;
  /// Only when the file has the optional "aggregate" section.
  std::optional<AggregationParams> aggregation;
  /// Only when the file has the optional "library" section.
  std::optional<CycleLibraryParams> library;
  std::optional<LibraryTrainingParams> library_training;
};

/// Reads every section of `task`; throws AssetError naming the file and field of the first
/// bad one.
TaskSections load_task_sections(const TaskConfig& task);

}  // namespace fg
