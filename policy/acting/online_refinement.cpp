#include "policy/acting/online_refinement.h"

#include <algorithm>
#include <memory>
#include <random>

#include "engine/json_reader.h"
#include "policy/acting/policy_controller.h"
#include "policy/core/policy_state.h"
#include "policy/learning/cycle_optimizer.h"
#include "policy/task_sections.h"

namespace fg {

RefineParams load_refine_params(const TaskConfig& task) {
  RefineParams p;
  if (!task.document.contains("refine")) return p;
  const JsonReader r = JsonReader(task.document, task.source_file).at("refine");
  p.generations = static_cast<int>(r.at("generations").integer_in(0, 10000));
  p.lambda = static_cast<int>(r.at("lambda").integer_in(4, 10000));
  p.sigma = r.at("sigma").number_in(1e-6, 10);
  if (r.has("rollouts_per_second"))
    p.rollouts_per_second = r.at("rollouts_per_second").number_in(0, 1e7);
  if (r.has("neighbours")) p.neighbours = static_cast<int>(r.at("neighbours").integer_in(0, 1000));
  return p;
}

StartJitter load_start_jitter(const JsonReader& r) {
  StartJitter j;
  j.starts = static_cast<int>(r.at("starts").integer_in(1, 64));
  j.goal_rotation = r.at("goal_rotation").number_in(0, M_PI);
  j.goal_offset = r.at("goal_offset").number_in(0, 0.1);
  j.velocity = r.at("velocity").number_in(0, 10);
  j.spin = r.at("spin").number_in(0, 100);
  return j;
}

namespace {

struct ScoredStart {
  SimSnapshot start;
  Goal goal;
};

// The exact start first, then the jittered copies, drawn from `seed` alone.
std::vector<ScoredStart> scored_starts(const SimSnapshot& start, const Goal& goal,
                                       const StartJitter& j, uint64_t seed) {
  std::vector<ScoredStart> out{{start, goal}};
  std::mt19937_64 rng(seed ^ 0x5DEECE66Dull);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::normal_distribution<double> normal;
  auto in_ball = [&] {
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    while (v.squaredNorm() > 1 || v.squaredNorm() < 1e-12);
    return v;
  };
  for (int i = 1; i < j.starts; ++i) {
    ScoredStart s{start, goal};
    const Eigen::Vector3d turn = j.goal_rotation * in_ball();
    s.goal.rotation =
        (Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * goal.rotation)
            .normalized();
    s.goal.angle += j.goal_rotation * unit(rng);
    s.goal.offset += j.goal_offset * in_ball();
    BodyState& object = s.start.bodies[kNumSegments];
    for (int a = 0; a < 3; ++a) {
      object.linear_velocity[a] += j.velocity * normal(rng);
      object.angular_velocity[a] += j.spin * normal(rng);
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace

const char* refine_choice_name(RefineChoice c) {
  switch (c) {
    case RefineChoice::kStored:
      return "stored";
    case RefineChoice::kCradle:
      return "cradle";
    case RefineChoice::kNeighbour:
      return "neighbour";
    case RefineChoice::kSearched:
      return "searched";
  }
  return "?";
}

uint64_t refine_cycle_seed(const RefineParams& params, uint64_t cycle) {
  return params.seed * 0x9E3779B97F4A7C15ull + cycle;
}

RefinedCycle refine_cycle(RolloutPool& pool, const PolicyFile& policy, const LearningSetup& setup,
                          const HandModel& hand, const SimSnapshot& start, const Goal& goal,
                          const RefineParams& params, uint64_t seed,
                          const RefineProgress& progress) {
  Simulation& sim = pool.simulation();
  sim.restore(start);
  const PolicyState feature = policy_state(sim, goal);
  // The policy's stored action (its library's recorded cycle when it has one) is where the
  // search starts.
  ActionVector start_action;
  GaitPoses stored;
  if (policy.library.empty()) {
    start_action = policy.policy.action(feature);
    stored = decode_action(policy.basis, hand, start_action);
  } else {
    stored = stored_poses(policy, hand, sim, goal);
    start_action = encode_action(policy.basis, stored.pose[0], stored.pose[1], stored.pose[2]);
  }
  RolloutSettings settings = setup.rollout;
  settings.value = policy_value_function(policy.policy);
  const std::vector<ScoredStart> starts = scored_starts(start, goal, params.jitter, seed);
  const int per_candidate = static_cast<int>(starts.size());
  const CandidateScorer score = [&](const std::vector<GaitPoses>& candidates) {
    std::vector<RolloutResult> r = pool.evaluate(start, goal, candidates, settings);
    for (size_t v = 1; v < starts.size(); ++v) {
      const std::vector<RolloutResult> rv =
          pool.evaluate(starts[v].start, starts[v].goal, candidates, settings);
      for (size_t i = 0; i < r.size(); ++i) r[i].objective += rv[i].objective;
    }
    for (RolloutResult& ri : r) ri.objective /= per_candidate;
    return r;
  };
  // The policy's own action and a cycle that only cradles the object compete with the search:
  // a short search must never make a cycle worse, and when every moving cycle is predicted to
  // drop the ball, holding it in the start pose may still keep it.
  RefinedCycle best;
  best.poses = stored;
  best.action = start_action;
  const std::vector<RolloutResult> fallback = score({best.poses, setup.cradle});
  best.rollout = fallback[0];
  best.stored_objective = fallback[0].objective;
  best.rollouts = 2 * per_candidate;
  if (fallback[1].objective < best.rollout.objective) {
    best.choice = RefineChoice::kCradle;
    best.poses = setup.cradle;
    best.action = encode_action(policy.basis, setup.cradle.pose[0], setup.cradle.pose[1],
                                setup.cradle.pose[2]);
    best.rollout = fallback[1];
  }
  if (progress && !progress(best)) return best;
  if (params.neighbours > 0) {
    const std::vector<int> near = policy.policy.nearest(feature, params.neighbours);
    std::vector<GaitPoses> candidates;
    for (int i : near)
      candidates.push_back(decode_action(policy.basis, hand, policy.policy.stored_action(i)));
    const std::vector<RolloutResult> tried = score(candidates);
    for (size_t i = 0; i < tried.size(); ++i) {
      if (tried[i].objective < best.rollout.objective) {
        best.choice = RefineChoice::kNeighbour;
        best.action = policy.policy.stored_action(near[i]);
        best.poses = candidates[i];
        best.rollout = tried[i];
      }
    }
    best.rollouts += static_cast<int>(tried.size()) * per_candidate;
    if (progress && !progress(best)) return best;
  }
  if (params.generations <= 0) return best;
  const int before_search = best.rollouts;
  OptimizerParams search = setup.optimizer;
  search.lambda = params.lambda;
  search.sigma = params.sigma;
  search.max_generations = params.generations;
  // Each generation's best replaces the choice only when strictly better (ties keep the
  // earlier), and is offered to `progress` at once: the search is anytime.
  const GenerationCallback after_generation = [&](const CycleOptimum& o) {
    if (o.rollout.objective < best.rollout.objective) {
      best.choice = RefineChoice::kSearched;
      best.action = o.action;
      best.poses = decode_action(policy.basis, hand, o.action);
      best.rollout = o.rollout;
    }
    best.rollouts = before_search + o.evaluations * per_candidate;
    return !progress || progress(best);
  };
  optimize_cycle(score, policy.basis, hand, start_action, search, seed, Eigen::MatrixXd(),
                 after_generation);
  return best;
}

ActionSource refined_action_source(const PolicyFile& policy, const LearningSetup& setup,
                                   const HandModel& hand, RolloutPool& pool,
                                   const RefineParams& params) {
  auto cycle = std::make_shared<uint64_t>(0);
  return [&policy, &setup, &hand, &pool, params, cycle](const Simulation& sim, const Goal& goal) {
    return refine_cycle(pool, policy, setup, hand, sim.save(), goal, params,
                        refine_cycle_seed(params, (*cycle)++))
        .poses;
  };
}

Refiner::Refiner(const Assets& assets, const TaskSections& sections, int threads)
    : hand_(assets.hand), setup_(make_learning_setup(assets, sections)), pool_(assets, threads) {}

Refiner::Refiner(const Assets& assets, int threads)
    : hand_(assets.hand), setup_(make_learning_setup(assets)), pool_(assets, threads) {}

ActionSource Refiner::source(const PolicyFile& policy, const RefineParams& params) {
  return refined_action_source(policy, setup_, hand_, pool_, params);
}

}  // namespace fg
