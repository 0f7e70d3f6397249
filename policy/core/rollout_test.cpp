// One simulated cycle (policy/core/rollout.cpp): the hold check after the goal is reached and the
// look-ahead that counts a ball flung by the release as a drop.
#include "policy/core/rollout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/episode.h"
#include "policy/learning/learning_setup.h"

namespace fg {
namespace {

struct BallRollout {
  BallRollout()
      : assets(load_assets(FG_ASSETS_DIR, "ball")),
        setup(make_learning_setup(assets)),
        sim(assets.hand, assets.world, *assets.task, assets.start_pose()),
        poses(decode_action(setup.basis, assets.hand, setup.initial_action)) {}
  Assets assets;
  LearningSetup setup;
  Simulation sim;
  GaitPoses poses;
};

// A cycle that starts at the goal holds it and is checked for hold_check_seconds; a ball
// spinning through the goal is not a hold (the flick the optimiser would otherwise learn).
TEST(Rollout, HoldIsCheckedAfterTheGoalIsReached) {
  BallRollout f;
  ASSERT_GT(f.setup.rollout.hold_check_seconds, 0.1);
  const Goal at_start;  // identity orientation, zero offset: the start state
  const SimSnapshot start = f.sim.initial_snapshot();
  const RolloutResult still = run_cycle(f.sim, start, at_start, f.poses, f.setup.rollout);
  EXPECT_TRUE(still.holding);
  EXPECT_GE(still.steps, std::lround(f.setup.rollout.hold_check_seconds / f.sim.dt()));
  EXPECT_LE(f.sim.task().goal_ratio(still.object_after, at_start), 1.0);

  SimSnapshot spinning = start;
  spinning.bodies[kNumSegments].angular_velocity = {0.0, 0.0, 30.0};
  const RolloutResult flick = run_cycle(f.sim, spinning, at_start, f.poses, f.setup.rollout);
  EXPECT_FALSE(flick.holding) << "error after the hold check " << flick.error_after;
}

// A ball thrown out of the hand that is still inside the drop distance when a (shortened)
// cycle ends is a drop, and the simulation is left at the cycle's end, not after the look-ahead.
TEST(Rollout, ABallLeavingAfterTheCycleEndsIsADrop) {
  BallRollout f;
  RolloutSettings settings = f.setup.rollout;
  settings.controller.min_phase_time = settings.controller.max_phase_time = f.sim.dt();
  Goal far;
  far.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  SimSnapshot thrown = f.sim.initial_snapshot();
  const Eigen::Vector3d toward_thumb = f.sim.hand_to_world().linear() * Eigen::Vector3d::UnitY();
  for (int k = 0; k < 3; ++k)
    thrown.bodies[kNumSegments].linear_velocity[k] = 1.5 * toward_thumb[k];
  const RolloutResult r = run_cycle(f.sim, thrown, far, f.poses, settings);
  EXPECT_FALSE(f.assets.task->dropped(r.object_after)) << "still inside when the cycle ended";
  EXPECT_TRUE(r.dropped);
  EXPECT_EQ(f.sim.steps() - thrown.steps, r.steps);
  EXPECT_EQ((f.sim.object_state().position - r.object_after.position).norm(), 0.0);

  const RolloutResult resting = run_cycle(f.sim, f.sim.initial_snapshot(), far, f.poses, settings);
  EXPECT_FALSE(resting.dropped);
}

// Training and playback step through the same cycle runner: a rollout of a cycle ends in
// exactly the state an episode driven by the same poses is in when its first cycle completes.
TEST(Rollout, ACycleEndsWhereAnEpisodeCycleEnds) {
  for (const TaskEntry& entry : registered_tasks()) {
    const char* task = entry.name;
    const Assets assets = load_assets(FG_ASSETS_DIR, task);
    const LearningSetup setup = make_learning_setup(assets);
    const GaitPoses poses = decode_action(setup.basis, assets.hand, setup.initial_action);
    Goal far = assets.task->default_goal();
    far.angle = 3.0;  // an angle goal far from the start, so the cycle runs to its end
    Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
    RolloutSettings settings = setup.rollout;
    const RolloutResult r = run_cycle(sim, sim.initial_snapshot(), far, poses, settings);
    ASSERT_FALSE(r.holding) << task;

    Episode episode(assets, far);
    int calls = 0, steps = 0, steps_at_end = -1;
    uint64_t end_hash = 0;
    // The source is asked for the next cycle's poses the step the cycle completes, before the
    // hand is retargeted: that is the state the rollout ends in.
    episode.set_action_source([&](const Simulation& s, const Goal&) {
      if (++calls == 2) {
        end_hash = snapshot_hash(s.save());
        steps_at_end = steps;
      }
      return poses;
    });
    while (calls < 2 && steps < 1000) {
      episode.step();
      ++steps;
    }
    ASSERT_FALSE(r.dropped) << task;
    EXPECT_GT(r.steps, 10) << task;
    EXPECT_EQ(steps_at_end + 1, r.steps) << task;
    EXPECT_EQ(end_hash, snapshot_hash(sim.save())) << task;
  }
}

}  // namespace
}  // namespace fg
