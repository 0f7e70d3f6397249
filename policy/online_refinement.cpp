#include "policy/online_refinement.h"

#include <algorithm>
#include <memory>

#include "engine/json_reader.h"
#include "policy/cycle_optimizer.h"
#include "policy/policy_controller.h"
#include "policy/policy_state.h"

namespace fg {

RefineParams load_refine_params(const TaskConfig& task) {
  RefineParams p;
  if (!task.document.contains("refine")) return p;
  const JsonReader r = JsonReader(task.document, task.source_file).at("refine");
  p.generations = static_cast<int>(r.at("generations").integer_in(0, 10000));
  p.lambda = static_cast<int>(r.at("lambda").integer_in(4, 10000));
  p.sigma = r.at("sigma").number_in(1e-6, 10);
  return p;
}

ActionSource refined_action_source(const PolicyFile& policy, const LearningSetup& setup,
                                   const HandModel& hand, RolloutPool& pool,
                                   const RefineParams& params) {
  auto cycle = std::make_shared<uint64_t>(0);
  return [&policy, &setup, &hand, &pool, params, cycle](const Simulation& sim, const Goal& goal) {
    const ActionVector start_action = policy.policy.action(policy_state(sim, goal));
    RolloutSettings settings = setup.rollout;
    settings.value = policy_value_function(policy.policy);
    OptimizerParams search = setup.optimizer;
    search.lambda = params.lambda;
    search.sigma = params.sigma;
    search.max_generations = params.generations;
    const SimSnapshot now = sim.save();
    // The policy's own action and a cycle that only cradles the object compete with the search:
    // a short search must never make a cycle worse, and when every moving cycle is predicted to
    // drop the ball, holding it in the start pose may still keep it.
    const GaitPoses as_is = decode_action(policy.basis, hand, start_action);
    const std::vector<RolloutResult> fallback =
        pool.evaluate(now, goal, {as_is, setup.cradle}, settings);
    const uint64_t seed = params.seed * 0x9E3779B97F4A7C15ull + (*cycle)++;
    const CycleOptimum best =
        optimize_cycle(pool, policy.basis, hand, now, goal, start_action, search, settings, seed);
    // Ties go to the earlier of as-is, cradle, searched.
    if (fallback[0].objective <= std::min(fallback[1].objective, best.rollout.objective))
      return as_is;
    if (fallback[1].objective <= best.rollout.objective) return setup.cradle;
    return decode_action(policy.basis, hand, best.action);
  };
}

Refiner::Refiner(const Assets& assets, int threads)
    : hand_(assets.hand), setup_(make_learning_setup(assets)), pool_(assets, threads) {}

ActionSource Refiner::source(const PolicyFile& policy, const RefineParams& params) {
  return refined_action_source(policy, setup_, hand_, pool_, params);
}

}  // namespace fg
