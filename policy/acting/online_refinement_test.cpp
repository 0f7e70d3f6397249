// Online refinement (policy/acting/online_refinement.cpp) with the shipped knob policy: the refined
// action is never predicted worse than the policy's own, and the answer does not depend on the
// number of threads searching.
#include "policy/acting/online_refinement.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/asset_error.h"
#include "policy/acting/policy_controller.h"

namespace fg {
namespace {

struct KnobRefinement {
  KnobRefinement()
      : assets(load_assets(FG_ASSETS_DIR, "knob")),
        policy(load_policy_file(shipped_policy_path(assets), assets)),
        setup(make_learning_setup(assets)),
        sim(assets.hand, assets.world, *assets.task, assets.start_pose()) {
    goal.angle = 1.2;
    params.generations = 3;
    params.lambda = 12;
    params.seed = 5;
  }
  // The objective of one cycle of `poses` from the simulation's current state.
  double predicted(RolloutPool& pool, const GaitPoses& poses) {
    RolloutSettings settings = setup.rollout;
    settings.value = policy_value_function(policy.policy);
    return pool.evaluate(sim.save(), goal, {poses}, settings)[0].objective;
  }
  Assets assets;
  PolicyFile policy;
  LearningSetup setup;
  Simulation sim;
  Goal goal;
  RefineParams params;
};

TEST(OnlineRefinement, NeverPredictedWorseThanThePolicyAction) {
  KnobRefinement f;
  RolloutPool pool(f.assets, 1);
  const GaitPoses as_is = policy_action_source(f.policy, f.assets.hand)(f.sim, f.goal);
  const GaitPoses refined =
      refined_action_source(f.policy, f.setup, f.assets.hand, pool, f.params)(f.sim, f.goal);
  const double before = f.predicted(pool, as_is), after = f.predicted(pool, refined);
  EXPECT_LE(after, before);
  // Three generations of twelve find something better than replaying the stored action here.
  EXPECT_LT(after, before - 1e-6);
  EXPECT_FALSE(as_is == refined);
}

TEST(OnlineRefinement, SameAnswerForAnyThreadCountAndNewSeedsPerCycle) {
  KnobRefinement f;
  RolloutPool one(f.assets, 1), two(f.assets, 2);
  ActionSource a = refined_action_source(f.policy, f.setup, f.assets.hand, one, f.params);
  ActionSource b = refined_action_source(f.policy, f.setup, f.assets.hand, two, f.params);
  const GaitPoses a1 = a(f.sim, f.goal), b1 = b(f.sim, f.goal);
  EXPECT_TRUE(a1 == b1);
  // The second cycle of a source searches with another seed, so it is a different search.
  const GaitPoses a2 = a(f.sim, f.goal), b2 = b(f.sim, f.goal);
  EXPECT_TRUE(a2 == b2);
  EXPECT_FALSE(a1 == a2);
}

// Scoring over jittered starts: copies with zero jitter average to the exact objective at the
// cost of their rollouts; real jitter changes the score, the same way for any thread count.
TEST(OnlineRefinement, JitteredStartsAverageTheObjectiveDeterministically) {
  KnobRefinement f;
  RolloutPool one(f.assets, 1), two(f.assets, 2);
  const SimSnapshot start = f.sim.save();
  f.params.generations = 0;
  const RefinedCycle exact =
      refine_cycle(one, f.policy, f.setup, f.assets.hand, start, f.goal, f.params, 9);
  EXPECT_EQ(exact.rollouts, 2);

  f.params.jitter.starts = 3;
  const RefinedCycle copies =
      refine_cycle(one, f.policy, f.setup, f.assets.hand, start, f.goal, f.params, 9);
  EXPECT_NEAR(copies.stored_objective, exact.stored_objective, 1e-12);
  EXPECT_EQ(copies.rollouts, 6);

  f.params.jitter.goal_rotation = 0.3;
  f.params.jitter.spin = 0.5;
  const RefinedCycle a =
      refine_cycle(one, f.policy, f.setup, f.assets.hand, start, f.goal, f.params, 9);
  const RefinedCycle b =
      refine_cycle(two, f.policy, f.setup, f.assets.hand, start, f.goal, f.params, 9);
  EXPECT_GT(std::abs(a.stored_objective - exact.stored_objective), 1e-6);
  EXPECT_EQ(a.stored_objective, b.stored_objective);
  // The figures other than the score are the exact start's.
  RolloutSettings settings = f.setup.rollout;
  settings.value = policy_value_function(f.policy.policy);
  EXPECT_EQ(a.rollout.error_after, one.evaluate(start, f.goal, {a.poses}, settings)[0].error_after);
}

// The ball ships with a refine section, the knob (whose dial policy needs none) without one; a
// bad field is named.
TEST(OnlineRefinement, TaskFilesSayWhetherAndHowToRefine) {
  const std::string assets = FG_ASSETS_DIR;
  EXPECT_FALSE(refining(load_refine_params(load_task_config(assets + "/tasks/knob.json"))));
  const RefineParams ball = load_refine_params(load_task_config(assets + "/tasks/ball.json"));
  EXPECT_TRUE(refining(ball));
  EXPECT_GE(ball.lambda, 4);
  nlohmann::json doc = JsonReader::parse_file(assets + "/tasks/ball.json");
  doc["refine"]["lambda"] = 2;
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("fg_refine_test_" + std::to_string(getpid()) + ".json"))
                               .string();
  std::ofstream(file) << doc.dump();
  try {
    load_refine_params(load_task_config(file));
    ADD_FAILURE() << "lambda 2 loaded";
  } catch (const AssetError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": refine.lambda: expected an integer in [4, 10000], got 2");
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace fg
