#include "policy/learning_setup.h"

#include <stdexcept>

#include "engine/asset_error.h"
#include "policy/evaluation.h"
#include "policy/task_sections.h"

namespace fg {

namespace {

LearningSetup build(const Assets& assets, const ControllerParams& controller,
                    const ObjectiveParams& objective, const OptimizerParams& optimizer,
                    const EvalParams& eval) {
  const TaskConfig& config = assets.task->config();
  LearningSetup s;
  s.basis = build_pose_basis(assets.poses);
  s.rollout.controller = controller;
  s.rollout.objective = objective;
  s.optimizer = optimizer;
  // The optimiser's hold check is the evaluation's success criterion: held for hold_seconds.
  s.rollout.hold_check_seconds = eval.hold_seconds;
  std::array<JointVector, 3> initial;
  for (int i = 0; i < 3; ++i) {
    try {
      initial[i] = assets.poses.get(s.optimizer.initial_poses[i]);
    } catch (const std::invalid_argument& e) {
      throw AssetError(config.source_file, "optimizer.initial_poses[" + std::to_string(i) + "]",
                       e.what());
    }
  }
  s.initial_action = encode_action(s.basis, initial[0], initial[1], initial[2]);
  s.cradle.pose.fill(assets.start_pose());
  return s;
}

}  // namespace

LearningSetup make_learning_setup(const Assets& assets, const TaskSections& sections) {
  return build(assets, sections.controller, sections.objective, sections.optimizer, sections.eval);
}

LearningSetup make_learning_setup(const Assets& assets) {
  const TaskConfig& config = assets.task->config();
  // In this order, so the error names the same section as before.
  const ControllerParams controller = load_controller_params(config);
  const ObjectiveParams objective = load_objective_params(config);
  const OptimizerParams optimizer = load_optimizer_params(config);
  const EvalParams eval = load_eval_params(config);
  return build(assets, controller, objective, optimizer, eval);
}

}  // namespace fg
