// The pipelined planner (policy/acting/cycle_planner.cpp) on the ball with the shipped policy: the
// plan for cycle 1 equals a synchronous refinement from the state cycle 0 is predicted to end
// in, for any thread count; a plan that is not ready falls back to the stored action and is
// counted; a partial (budget-cut) plan that beats the stored prediction is used.
#include "policy/acting/cycle_planner.h"

#include <gtest/gtest.h>

#include "policy/acting/policy_controller.h"
#include "policy/core/policy_state.h"

namespace fg {
namespace {

struct BallPlanning {
  BallPlanning()
      : assets(load_assets(FG_ASSETS_DIR, "ball")),
        policy(load_policy_file(shipped_policy_path(assets), assets)),
        setup(make_learning_setup(assets)) {
    // 70 degrees about a tilted axis: far enough that every cycle works.
    goal.rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(1.22, Eigen::Vector3d(1, 1, 0).normalized()));
    params.generations = 2;
    params.lambda = 8;
    params.seed = 3;
  }
  // Steps `episode` until its second cycle has begun; false if it never does.
  static bool run_to_second_cycle(Episode& episode) {
    for (int i = 0; i < 400; ++i) {
      episode.step();
      if (episode.controller().cycles >= 1) return true;
    }
    return false;
  }
  Assets assets;
  PolicyFile policy;
  LearningSetup setup;
  Goal goal;
  RefineParams params;
};

double max_difference(const GaitPoses& a, const GaitPoses& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, (a.pose[i] - b.pose[i]).cwiseAbs().maxCoeff());
  return d;
}

TEST(CyclePlanner, PlanEqualsSynchronousRefinementFromThePredictedState) {
  BallPlanning f;
  for (int threads : {1, 2}) {
    CyclePlanner planner(f.assets, f.policy, f.setup, f.params, 0, PlannerClock::kBudgeted,
                         threads);
    Episode episode(f.assets, f.goal);
    episode.set_action_source(planner.source());
    SimSnapshot predicted;
    ASSERT_TRUE(planner.predicted_start(predicted));
    ASSERT_TRUE(BallPlanning::run_to_second_cycle(episode));
    RolloutPool pool(f.assets, 1);
    const RefinedCycle sync = refine_cycle(pool, f.policy, f.setup, f.assets.hand, predicted,
                                           f.goal, f.params, refine_cycle_seed(f.params, 0));
    EXPECT_LE(max_difference(episode.current_poses(), sync.poses), 1e-9) << threads << " threads";
    const PlannerStats s = planner.stats();
    EXPECT_EQ(s.cycles, 2);
    EXPECT_EQ(s.fell_back, 1);  // the first cycle has no plan before it
    EXPECT_EQ(s.planned + s.stored_better, 1);
    EXPECT_EQ(s.planned, sync.choice != RefineChoice::kStored ? 1 : 0);
  }
}

TEST(CyclePlanner, LatePlanFallsBackToTheStoredActionAndIsCounted) {
  BallPlanning f;
  // One rollout per simulated second buys nothing in a 0.3 s cycle: never ready.
  CyclePlanner planner(f.assets, f.policy, f.setup, f.params, 1.0, PlannerClock::kBudgeted, 1);
  Episode episode(f.assets, f.goal);
  episode.set_action_source(planner.source());
  for (int i = 0; i < 400 && episode.controller().cycles < 1; ++i) episode.step();
  ASSERT_EQ(episode.controller().cycles, 1);
  const GaitPoses stored = stored_poses(f.policy, f.assets.hand, episode.sim(), f.goal);
  EXPECT_EQ(max_difference(episode.current_poses(), stored), 0.0);
  EXPECT_EQ(planner.stats().fell_back, 2);
  EXPECT_EQ(planner.stats().planned, 0);
}

TEST(CyclePlanner, PartialPlanThatBeatsTheStoredActionIsUsed) {
  BallPlanning f;
  f.params.generations = 10;
  // 60 rollouts per simulated second: the stored/cradle pair and a few generations of 8 in a
  // ~0.3 s cycle, far fewer than the 10 asked for.
  CyclePlanner planner(f.assets, f.policy, f.setup, f.params, 60, PlannerClock::kBudgeted, 2);
  Episode episode(f.assets, f.goal);
  episode.set_action_source(planner.source());
  SimSnapshot predicted;
  ASSERT_TRUE(planner.predicted_start(predicted));
  ASSERT_TRUE(BallPlanning::run_to_second_cycle(episode));
  const PlannerStats s = planner.stats();
  ASSERT_EQ(s.planned + s.stored_better, 1);
  EXPECT_LT(s.rollouts, 2 + 10 * 8);
  EXPECT_LT(s.planned_objective, s.stored_objective);
  EXPECT_EQ(s.planned, 1);
}

TEST(CyclePlanner, WallClockPlannerNeverBlocksTheCaller) {
  BallPlanning f;
  f.params.generations = 50;
  f.params.lambda = 40;
  CyclePlanner planner(f.assets, f.policy, f.setup, f.params, 0, PlannerClock::kWallClock, 1);
  Episode episode(f.assets, f.goal);
  episode.set_action_source(planner.source());
  // Two thousand rollouts cannot be done while the episode steps flat out: the boundaries hand
  // over whatever is ready, and the goal change restarts the plan.
  Goal other = f.goal;
  other.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitZ()));
  planner.goal_changed(other);
  episode.set_goal(other);
  for (int i = 0; i < 200; ++i) episode.step();
  const PlannerStats s = planner.stats();
  EXPECT_GE(s.cycles, 2);
  EXPECT_EQ(s.restarts, 1);
  EXPECT_EQ(s.planned + s.stored_better + s.fell_back, s.cycles);
}

}  // namespace
}  // namespace fg
