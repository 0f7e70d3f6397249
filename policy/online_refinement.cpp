#include "policy/online_refinement.h"

#include <memory>

#include "policy/cycle_optimizer.h"
#include "policy/policy_state.h"

namespace fg {

ActionSource refined_action_source(const PolicyFile& policy, const LearningSetup& setup,
                                   const HandModel& hand, RolloutPool& pool,
                                   const RefineParams& params) {
  auto cycle = std::make_shared<uint64_t>(0);
  return [&policy, &setup, &hand, &pool, params, cycle](const Simulation& sim, const Goal& goal) {
    const ActionVector start_action = policy.policy.action(policy_state(sim, goal));
    RolloutSettings settings = setup.rollout;
    settings.value = [&policy](const Simulation& s, const Goal& g) {
      return policy.policy.value(policy_state(s, g));
    };
    OptimizerParams search = setup.optimizer;
    search.lambda = params.lambda;
    search.sigma = params.sigma;
    search.max_generations = params.generations;
    const SimSnapshot now = sim.save();
    // The policy's own action competes too: a short search must never make a cycle worse.
    const std::vector<RolloutResult> as_is =
        pool.evaluate(now, goal, {decode_action(policy.basis, hand, start_action)}, settings);
    const uint64_t seed = params.seed * 0x9E3779B97F4A7C15ull + (*cycle)++;
    const CycleOptimum best =
        optimize_cycle(pool, policy.basis, hand, now, goal, start_action, search, settings, seed);
    const bool keep = as_is[0].objective <= best.rollout.objective;
    return decode_action(policy.basis, hand, keep ? start_action : best.action);
  };
}

}  // namespace fg
