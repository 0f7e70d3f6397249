// Learning-side costs: one rollout (a full gait cycle), a population of 60 on 1 and 2 threads,
// one k-NN policy query at the paper's ~350 states and beyond and on the shipped ball policy,
// and the shipped ball policy's choice among its recorded cycles.
//   build/policy/policy_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <optional>
#include <random>

#include "policy/acting/knn_policy.h"
#include "policy/core/policy_state.h"
#include "policy/core/rollout_pool.h"
#include "policy/formats/policy_file.h"
#include "policy/learning/learning_setup.h"

namespace fg {
namespace {

struct Scene {
  explicit Scene(const char* task)
      : assets(load_assets(FG_ASSETS_DIR, task)), setup(make_learning_setup(assets)) {
    std::mt19937_64 rng(1);
    // Candidates around the cold-start action, like CMA-ES's first generation.
    for (int i = 0; i < 60; ++i) {
      ActionVector a = setup.initial_action;
      for (int j = 0; j < kActionSize; ++j)
        a[j] += setup.optimizer.sigma * (2 * uniform01(rng) - 1);
      candidates.push_back(decode_action(setup.basis, assets.hand, a));
    }
  }
  Assets assets;
  LearningSetup setup;
  std::vector<GaitPoses> candidates;
};

void BM_Rollout(benchmark::State& state, const char* task) {
  Scene scene(task);
  RolloutPool pool(scene.assets, 1);
  const SimSnapshot start = pool.simulation().initial_snapshot();
  const Goal goal = scene.assets.task->default_goal();
  int64_t steps = 0;
  size_t i = 0;
  for (auto _ : state) {
    const RolloutResult r =
        run_cycle(pool.simulation(), start, goal, scene.candidates[i++ % 60], scene.setup.rollout);
    steps += r.steps;
    benchmark::DoNotOptimize(r.objective);
  }
  state.counters["rollouts_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
  state.counters["steps_per_rollout"] = static_cast<double>(steps) / state.iterations();
}
BENCHMARK_CAPTURE(BM_Rollout, knob, "knob")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Rollout, ball, "ball")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Population(benchmark::State& state, const char* task) {
  Scene scene(task);
  RolloutPool pool(scene.assets, static_cast<int>(state.range(0)));
  const SimSnapshot start = pool.simulation().initial_snapshot();
  const Goal goal = scene.assets.task->default_goal();
  for (auto _ : state)
    benchmark::DoNotOptimize(pool.evaluate(start, goal, scene.candidates, scene.setup.rollout));
  state.counters["rollouts_per_s"] =
      benchmark::Counter(60.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Population, knob, "knob")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Population, ball, "ball")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PolicyQuery(benchmark::State& state) {
  KnnPolicy policy(6);
  std::mt19937_64 rng(3);
  auto random_state = [&] {
    PolicyState s;
    for (int j = 0; j < kNumJoints; ++j) s.q[j] = uniform01(rng);
    s.rotation = Eigen::Quaterniond(uniform01(rng), uniform01(rng), uniform01(rng), uniform01(rng))
                     .normalized();
    s.position = Eigen::Vector3d(uniform01(rng), uniform01(rng), uniform01(rng));
    return s;
  };
  for (int i = 0; i < state.range(0); ++i)
    policy.add(random_state(), -uniform01(rng), ActionVector::Constant(i));
  const PolicyState query = random_state();
  for (auto _ : state) benchmark::DoNotOptimize(policy.action(query));
}
BENCHMARK(BM_PolicyQuery)->Arg(350)->Arg(1000)->Arg(1896)->Unit(benchmark::kMicrosecond);

// One query of the shipped ball policy (its real states) at the start state, 60 degrees from a
// goal: what every ball cycle pays.
void BM_ShippedBallPolicyQuery(benchmark::State& state) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  const PolicyFile file = load_policy_file(shipped_policy_path(assets), assets);
  Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  Goal goal;
  goal.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(1.05, Eigen::Vector3d(1, 1, 0).normalized()));
  const PolicyState query = policy_state(sim, goal);
  state.counters["states"] = file.policy.size();

  for (auto _ : state) benchmark::DoNotOptimize(file.policy.action(query));
}
BENCHMARK(BM_ShippedBallPolicyQuery)->Unit(benchmark::kMicrosecond);

// Queries where ball episodes go: near stored states of the shipped ball policy (each turned
// by 0.1 rad and its joints moved by 0.05 rad), one after another.
void BM_ShippedBallPolicyVisitedQuery(benchmark::State& state) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  const PolicyFile file = load_policy_file(shipped_policy_path(assets), assets);
  std::mt19937_64 rng(3);
  std::vector<PolicyState> queries;
  for (int i = 0; i < 256; ++i) {
    PolicyState s = file.policy.state(static_cast<int>(rng() % file.policy.size()));
    const Eigen::Vector3d axis =
        Eigen::Vector3d(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
    s.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, axis.normalized())) * s.rotation;
    for (int j = 0; j < kNumJoints; ++j) s.q[j] += 0.05 * (2 * uniform01(rng) - 1);
    queries.push_back(s);
  }
  state.counters["states"] = file.policy.size();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(file.policy.action(queries[i++ % queries.size()]));
}
BENCHMARK(BM_ShippedBallPolicyVisitedQuery)->Unit(benchmark::kMicrosecond);

// The shipped ball policy, or none (the benchmark marked skipped) when it has no cycle library.
std::optional<PolicyFile> shipped_ball_with_library(benchmark::State& state) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  PolicyFile file = load_policy_file(shipped_policy_path(assets), assets);
  if (!file.library.empty()) return file;
  state.SkipWithError("the shipped ball policy has no cycle library");
  return std::nullopt;
}

// The shipped ball policy's choice among its recorded cycles (policy/acting/cycle_library.h) from
// states its records started in (joints moved by 0.05 rad, the ball turned), for goals 60
// degrees away: what every ball cycle pays when the policy has a library.
void BM_ShippedBallLibraryChoice(benchmark::State& state) {
  const std::optional<PolicyFile> shipped = shipped_ball_with_library(state);
  if (!shipped) return;
  const PolicyFile& file = *shipped;
  std::mt19937_64 rng(3);
  struct Query {
    JointVector q;
    ObjectState object;
    Goal goal;
  };
  std::vector<Query> queries;
  for (int i = 0; i < 256; ++i) {
    const CycleRecord& r = file.library.record(rng() % file.library.size());
    Query query{r.q, ObjectState{}, Goal{}};
    for (int j = 0; j < kNumJoints; ++j) query.q[j] += 0.05 * (2 * uniform01(rng) - 1);
    query.object.position = r.position;
    const Eigen::Vector3d axis =
        Eigen::Vector3d(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5);
    query.goal.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(1.05, axis.normalized()));
    queries.push_back(query);
  }
  state.counters["records"] = static_cast<double>(file.library.size());
  file.library.nearest(queries[0].q, queries[0].object.position);  // the k-d tree, untimed
  size_t i = 0;
  for (auto _ : state) {
    const Query& query = queries[i++ % queries.size()];
    benchmark::DoNotOptimize(file.library.choose(query.q, query.object, query.goal));
  }
}
BENCHMARK(BM_ShippedBallLibraryChoice)->Unit(benchmark::kMicrosecond);

// The same choice from a library that has found no successors yet (the first cycles after a
// policy loads): every search node's successors are found by a tree search.
void BM_ShippedBallLibraryChoiceCold(benchmark::State& state) {
  const std::optional<PolicyFile> shipped = shipped_ball_with_library(state);
  if (!shipped) return;
  const PolicyFile& file = *shipped;
  std::mt19937_64 rng(3);
  for (auto _ : state) {
    state.PauseTiming();
    CycleLibrary fresh = file.library;
    const CycleRecord& r = fresh.record(rng() % fresh.size());
    fresh.nearest(r.q, r.position);  // builds the k-d tree, outside the timing
    Goal goal;
    goal.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(1.05, Eigen::Vector3d::UnitX()));
    ObjectState object;
    object.position = r.position;
    state.ResumeTiming();
    benchmark::DoNotOptimize(fresh.choose(r.q, object, goal));
  }
}
BENCHMARK(BM_ShippedBallLibraryChoiceCold)->Unit(benchmark::kMillisecond)->Iterations(20);

// One search for the 32 records nearest a start of the shipped ball library (joints moved by
// 0.05 rad): the k-d tree (arg 1) against a scan of every record (arg 0).
void BM_ShippedBallLibraryNearest(benchmark::State& state) {
  const std::optional<PolicyFile> shipped = shipped_ball_with_library(state);
  if (!shipped) return;
  const PolicyFile& file = *shipped;
  std::mt19937_64 rng(4);
  std::vector<std::pair<JointVector, Eigen::Vector3d>> queries;
  for (int i = 0; i < 256; ++i) {
    const CycleRecord& r = file.library.record(rng() % file.library.size());
    JointVector q = r.q;
    for (int j = 0; j < kNumJoints; ++j) q[j] += 0.05 * (2 * uniform01(rng) - 1);
    queries.emplace_back(q, r.position);
  }
  const bool tree = state.range(0) == 1;
  size_t i = 0;
  for (auto _ : state) {
    const auto& [q, x] = queries[i++ % queries.size()];
    benchmark::DoNotOptimize(tree ? file.library.nearest(q, x)
                                  : file.library.nearest_brute_force(q, x));
  }
}
BENCHMARK(BM_ShippedBallLibraryNearest)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fg

BENCHMARK_MAIN();
