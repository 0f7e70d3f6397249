// One optimised cycle on the real tasks (issue: knob ±90°, ball 45°) and determinism of the
// parallel evaluation.
#include "policy/learning/cycle_optimizer.h"

#include <gtest/gtest.h>

#include "policy/learning/learning_setup.h"

namespace fg {
namespace {

constexpr double kDeg = M_PI / 180;

struct Fixture {
  explicit Fixture(const std::string& task)
      : assets(load_assets(FG_ASSETS_DIR, task)), setup(make_learning_setup(assets)) {}
  CycleOptimum optimize(const Goal& goal, int threads, uint64_t seed = 1) {
    RolloutPool pool(assets, threads);
    return optimize_cycle(pool, setup.basis, assets.hand, pool.simulation().initial_snapshot(),
                          goal, setup.initial_action, setup.optimizer, setup.rollout, seed);
  }
  Assets assets;
  LearningSetup setup;
};

void expect_knob_cycle(double goal_angle) {
  Fixture f("knob");
  Goal goal;
  goal.angle = goal_angle;
  const CycleOptimum best = f.optimize(goal, 2);
  const RolloutResult& r = best.rollout;
  const double turned = r.object_after.angle - r.object_before.angle;
  EXPECT_GT(std::copysign(1.0, goal_angle) * turned, 20 * kDeg)
      << "turned " << turned / kDeg << " deg";
  EXPECT_TRUE(r.reached_quality);
  // The release leaves the knob where the actuation put it.
  EXPECT_LT(std::abs(r.object_after.angle - r.object_after_actuation.angle), 2 * kDeg);
  EXPECT_FALSE(r.dropped);
}

TEST(CycleOptimizer, KnobTurnsTowardPlus90) { expect_knob_cycle(M_PI / 2); }

TEST(CycleOptimizer, KnobTurnsTowardMinus90) { expect_knob_cycle(-M_PI / 2); }

TEST(CycleOptimizer, BallRotatesTowardA45DegreeGoalAndStaysInHand) {
  Fixture f("ball");
  const Goal goal = f.assets.task->default_goal();  // 45 deg about the palm normal
  ASSERT_NEAR(rotation_angle_between(Eigen::Quaterniond::Identity(), goal.rotation), 45 * kDeg,
              1e-9);
  const CycleOptimum best = f.optimize(goal, 2);
  const RolloutResult& r = best.rollout;
  const Task& task = *f.assets.task;
  const double before = task.rotation_error(r.object_before, goal);
  const double after = task.rotation_error(r.object_after, goal);
  EXPECT_LT(after, before - 10 * kDeg)
      << "orientation error " << before / kDeg << " -> " << after / kDeg;
  EXPECT_FALSE(r.dropped);
  EXPECT_FALSE(task.dropped(r.object_after));
}

TEST(CycleOptimizer, SameSeedSameActionWithOneAndTwoThreads) {
  Fixture f("knob");
  f.setup.optimizer.max_generations = 4;
  Goal goal;
  goal.angle = 1.0;
  const CycleOptimum one = f.optimize(goal, 1, 7);
  const CycleOptimum two = f.optimize(goal, 2, 7);
  EXPECT_EQ(one.evaluations, two.evaluations);
  for (int i = 0; i < kActionSize; ++i) EXPECT_EQ(one.action[i], two.action[i]) << i;
  EXPECT_EQ(one.rollout.objective, two.rollout.objective);
  const CycleOptimum other_seed = f.optimize(goal, 2, 8);
  EXPECT_NE(one.action, other_seed.action);
}

TEST(RolloutPool, ResultsDoNotDependOnThreadCount) {
  Fixture f("knob");
  Goal goal;
  goal.angle = -1.0;
  std::vector<GaitPoses> candidates;
  for (const char* actuate : {"radial_sweep", "ulnar_sweep", "power", "spherical", "tripod"}) {
    GaitPoses g;
    g.pose = {f.assets.poses.get("cylindrical"), f.assets.poses.get(actuate),
              f.assets.start_pose()};
    candidates.push_back(g);
  }
  RolloutPool one(f.assets, 1), three(f.assets, 3);
  const SimSnapshot start = one.simulation().initial_snapshot();
  const auto a = one.evaluate(start, goal, candidates, f.setup.rollout);
  const auto b = three.evaluate(start, goal, candidates, f.setup.rollout);
  ASSERT_EQ(a.size(), candidates.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].objective, b[i].objective) << i;
    EXPECT_EQ(a[i].steps, b[i].steps) << i;
  }
  // Every candidate grasps, and the two sweeps turn the dial in opposite directions.
  for (const RolloutResult& r : a) EXPECT_TRUE(r.reached_quality);
  EXPECT_LT(a[0].object_after_actuation.angle, -0.01);
  EXPECT_GT(a[1].object_after_actuation.angle, 0.01);
}

}  // namespace
}  // namespace fg
