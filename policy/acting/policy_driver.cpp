#include "policy/acting/policy_driver.h"

#include "policy/acting/policy_controller.h"
#include "policy/task_sections.h"

namespace fg {

PolicyDriver::PolicyDriver(const Assets& assets, const PolicyFile& policy,
                           const RefineParams& refine, PlannerClock clock, int threads)
    : PolicyDriver(assets, load_task_sections(assets.task->config()), policy, refine, clock,
                   threads) {}

PolicyDriver::PolicyDriver(const Assets& assets, const TaskSections& sections,
                           const PolicyFile& policy, const RefineParams& refine, PlannerClock clock,
                           int threads)
    : assets_(assets), policy_(policy) {
  if (!refining(refine)) return;
  setup_ = std::make_unique<LearningSetup>(make_learning_setup(assets, sections));
  planner_ = std::make_unique<CyclePlanner>(assets, policy, *setup_, refine,
                                            refine.rollouts_per_second, clock, threads);
}

ActionSource PolicyDriver::source() {
  if (planner_) return planner_->source();
  return policy_action_source(policy_, assets_.hand);
}

void PolicyDriver::goal_changed(const Goal& goal) {
  if (planner_) planner_->goal_changed(goal);
}

}  // namespace fg
