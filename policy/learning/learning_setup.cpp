#include "policy/learning/learning_setup.h"

#include <stdexcept>

#include "engine/asset_error.h"
#include "policy/measuring/evaluation.h"
#include "policy/task_sections.h"

namespace fg {

LearningSetup make_learning_setup(const Assets& assets, const TaskSections& sections) {
  const TaskConfig& config = assets.task->config();
  LearningSetup s;
  s.basis = build_pose_basis(assets.poses);
  s.rollout.controller = sections.controller;
  s.rollout.objective = sections.objective;
  s.optimizer = sections.optimizer;
  // The optimiser's hold check is the evaluation's success criterion: held for hold_seconds.
  s.rollout.hold_check_seconds = sections.eval.hold_seconds;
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

LearningSetup make_learning_setup(const Assets& assets) {
  return make_learning_setup(assets, load_task_sections(assets.task->config()));
}

}  // namespace fg
