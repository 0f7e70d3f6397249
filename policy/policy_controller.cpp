#include "policy/policy_controller.h"

#include "policy/policy_state.h"

namespace fg {

GaitPoses stored_poses(const PolicyFile& policy, const HandModel& hand, const Simulation& sim,
                       const Goal& goal) {
  if (const std::optional<size_t> i = policy.library.choose(sim, goal))
    return policy.library.record(*i).poses;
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
