#include "policy/task_sections.h"

namespace fg {

TaskSections load_task_sections(const TaskConfig& task) {
  TaskSections s;
  // In file order, so the error names the first bad section.
  s.controller = load_controller_params(task);
  s.objective = load_objective_params(task);
  s.optimizer = load_optimizer_params(task);
  s.learning = load_learning_params(task);
  s.perturb = load_perturb_params(task);
  s.eval = load_eval_params(task);
  s.refine = load_refine_params(task);
  if (task.document.contains("aggregate")) s.aggregation = load_aggregation_params(task);
  if (task.document.contains("library")) {
    s.library = load_cycle_library_params(task);
    s.library_training = load_library_training_params(task);
  }
  return s;
}

}  // namespace fg
