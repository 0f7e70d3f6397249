#include "policy/acting/policy_controller.h"

#include "policy/core/policy_state.h"

namespace fg {

namespace {

// The current targets as all three poses: a cycle in which the hand keeps still.
GaitPoses staying_poses(const Simulation& sim) {
  GaitPoses stay;
  stay.pose.fill(sim.targets());
  return stay;
}

}  // namespace

GaitPoses stored_poses(const PolicyFile& policy, const HandModel& hand, const Simulation& sim,
                       const Goal& goal) {
  const CycleLibraryParams& library = policy.library.params();
  // A record replayed while the object still rolls starts from a state it never saw (drops of
  // the ball came from starts at 50-140 mm/s, README), so the hand waits for it to settle.
  if (!policy.library.empty() && library.settle_speed > 0 &&
      sim.object_state().linear_velocity.norm() > library.settle_speed)
    return staying_poses(sim);
  // The library scores where a record leaves the object's centre against where the goal wants
  // it, which for a box depends on the orientation asked for (Task::goal_position).
  Goal target = goal;
  target.offset = sim.task().goal_position(goal);
  if (const std::optional<size_t> i = policy.library.choose(sim, target))
    return policy.library.record(*i).poses;
  // Near the goal, where the controller would not leave a hold (its resume_ratio) and no recorded
  // cycle is predicted to bring the object nearer, an untried k-NN action is a gamble with the
  // object; keeping the release pose is what holding does.
  if (!policy.library.empty() &&
      sim.task().goal_ratio(sim.object_state(), goal) <= library.stay_ratio)
    return staying_poses(sim);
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
