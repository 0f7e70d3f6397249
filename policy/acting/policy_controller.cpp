#include "policy/acting/policy_controller.h"

#include "policy/core/policy_state.h"

namespace fg {

GaitPoses stored_poses(const PolicyFile& policy, const HandModel& hand, const Simulation& sim,
                       const Goal& goal) {
  if (const std::optional<size_t> i = policy.library.choose(sim, goal))
    return policy.library.record(*i).poses;
  // Near the goal, where the controller would not leave a hold (its resume_ratio) and no recorded
  // cycle is predicted to bring the object nearer, an untried k-NN action is a gamble with the
  // object; keeping the release pose is what holding does.
  if (!policy.library.empty() &&
      sim.task().goal_ratio(sim.object_state(), goal) <= policy.library.params().stay_ratio) {
    GaitPoses stay;
    stay.pose.fill(sim.targets());
    return stay;
  }
  return decode_action(policy.basis, hand, policy.policy.action(policy_state(sim, goal)));
}

ActionSource policy_action_source(const PolicyFile& policy, const HandModel& hand) {
  return [&policy, &hand](const Simulation& sim, const Goal& goal) {
    return stored_poses(policy, hand, sim, goal);
  };
}

ValueFunction policy_value_function(const KnnPolicy& policy) {
  return [&policy](const Simulation& sim, const Goal& goal) {
    return policy.value(policy_state(sim, goal));
  };
}

}  // namespace fg
