// The gait machine's loop: each phase tracks its own pose, a completed cycle leaves the targets
// for the caller, and the controller's state carries across cycles until it is reset.

#include "engine/cycle_runner.h"

#include <gtest/gtest.h>

#include "engine/assets.h"

namespace fg {
namespace {

TEST(CycleRunner, EachPhaseTracksItsPoseAndACompletedCycleWaitsForTheNext) {
  const Assets a = load_assets(FG_ASSETS_DIR, "knob");
  Simulation sim(a.hand, a.world, *a.task, a.start_pose());
  CycleRunner runner(sim, load_controller_params(a.task->config()));
  GaitPoses poses;
  poses.pose = {a.poses.get("dial_grip"), a.poses.get("power"), a.poses.get("relaxed")};
  Goal far;
  far.angle = 3.0;
  runner.begin_cycle(poses);
  EXPECT_EQ(sim.targets(), a.hand.clamp(poses.pose[0]));
  int transitions = 0;
  bool completed = false;
  for (int i = 0; i < 200 && !completed; ++i) {
    const CycleStep step = runner.advance();
    ASSERT_EQ(step.status, StepStatus::kOk);
    EXPECT_EQ(step.phase, runner.controller().phase);
    const ControllerEvent e = runner.update(step, far);
    completed = e.cycle_completed;
    if (e.transitioned) ++transitions;
    if (!completed) {
      const int phase = static_cast<int>(runner.controller().phase);
      EXPECT_EQ(sim.targets(), a.hand.clamp(poses.pose[phase])) << "step " << i;
    }
  }
  ASSERT_TRUE(completed);
  EXPECT_EQ(transitions, 3);
  // The release pose stays until the next cycle begins.
  EXPECT_EQ(sim.targets(), a.hand.clamp(poses.pose[2]));
  EXPECT_EQ(runner.controller().cycles, 1);
  EXPECT_EQ(runner.controller().phase, Phase::kApproach);
  runner.begin_cycle(poses);
  EXPECT_EQ(sim.targets(), a.hand.clamp(poses.pose[0]));
  EXPECT_EQ(runner.controller().cycles, 1);
  runner.reset_controller();
  EXPECT_EQ(runner.controller().cycles, 0);
}

// A hold begins once actuation has the goal within tolerance (here at once: the goal is where
// the dial starts). The hand then keeps the release pose, or with hold_in_place the joint
// angles it had when the hold began, so its fingers stay where they touch the object.
TEST(CycleRunner, AHoldKeepsTheReleasePoseOrTheJointsInPlace) {
  const Assets a = load_assets(FG_ASSETS_DIR, "knob");
  GaitPoses poses;
  poses.pose = {a.poses.get("dial_grip"), a.poses.get("power"), a.poses.get("relaxed")};
  const Goal here;
  for (bool in_place : {false, true}) {
    Simulation sim(a.hand, a.world, *a.task, a.start_pose());
    ControllerParams params = load_controller_params(a.task->config());
    params.hold_in_place = in_place;
    CycleRunner runner(sim, params);
    runner.begin_cycle(poses);
    bool held = false;
    for (int i = 0; i < 200 && !held; ++i) {
      const CycleStep step = runner.advance();
      ASSERT_EQ(step.status, StepStatus::kOk);
      runner.update(step, here);
      held = runner.controller().holding;
    }
    ASSERT_TRUE(held) << "in place " << in_place;
    const JointVector at_hold = sim.joint_angles();
    EXPECT_EQ(sim.targets(), in_place ? a.hand.clamp(at_hold) : a.hand.clamp(poses.pose[2]))
        << "in place " << in_place;
    for (int i = 0; i < 30; ++i) runner.update(runner.advance(), here);
    EXPECT_TRUE(runner.controller().holding);
    EXPECT_EQ(sim.targets(), in_place ? a.hand.clamp(at_hold) : a.hand.clamp(poses.pose[2]));
  }
}

}  // namespace
}  // namespace fg
