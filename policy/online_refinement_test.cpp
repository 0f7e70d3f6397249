// Online refinement (policy/online_refinement.cpp) with the shipped knob policy: the refined
// action is never predicted worse than the policy's own, and the answer does not depend on the
// number of threads searching.
#include "policy/online_refinement.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/asset_error.h"
#include "policy/policy_controller.h"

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

bool same_poses(const GaitPoses& a, const GaitPoses& b) {
  for (int i = 0; i < 3; ++i) {
    if (a.pose[i] != b.pose[i]) return false;
  }
  return true;
}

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
  EXPECT_FALSE(same_poses(as_is, refined));
}

TEST(OnlineRefinement, SameAnswerForAnyThreadCountAndNewSeedsPerCycle) {
  KnobRefinement f;
  RolloutPool one(f.assets, 1), two(f.assets, 2);
  ActionSource a = refined_action_source(f.policy, f.setup, f.assets.hand, one, f.params);
  ActionSource b = refined_action_source(f.policy, f.setup, f.assets.hand, two, f.params);
  const GaitPoses a1 = a(f.sim, f.goal), b1 = b(f.sim, f.goal);
  EXPECT_TRUE(same_poses(a1, b1));
  // The second cycle of a source searches with another seed, so it is a different search.
  const GaitPoses a2 = a(f.sim, f.goal), b2 = b(f.sim, f.goal);
  EXPECT_TRUE(same_poses(a2, b2));
  EXPECT_FALSE(same_poses(a1, a2));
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
