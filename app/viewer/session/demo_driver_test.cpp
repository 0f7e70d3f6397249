// The demo's goal changes: a random first goal, a new one after the time limit, after a goal
// has been held for the hold time, and after a drop; goals set by the user restart the clock.
// Headless Sessions on the shipped assets and policies, refinement off.
#include "app/viewer/session/demo_driver.h"

#include <ode/ode.h>

#include <gtest/gtest.h>

namespace fg::viewer {
namespace {

bool same_goal(const Goal& a, const Goal& b) {
  return a.angle == b.angle && a.rotation.isApprox(b.rotation, 0) && a.offset == b.offset;
}

// Steps until the driver reports an event or `seconds` of simulated time pass.
DemoEvent run_until_event(Session& s, DemoDriver& d, double seconds, int* steps = nullptr) {
  const int n = static_cast<int>(seconds / s.episode().sim().dt());
  for (int i = 0; i < n; ++i) {
    s.step();
    const DemoEvent e = d.after_step(s);
    if (e != DemoEvent::kNone) {
      if (steps) *steps = i + 1;
      return e;
    }
  }
  if (steps) *steps = n;
  return DemoEvent::kNone;
}

TEST(DemoDriver, UsesTheTasksEvalSectionAndStartsOnARandomGoal) {
  Session s(default_assets_dir(), "ball");
  s.set_refine_enabled(false);  // each reset would search for a while
  DemoDriver d(s);
  EXPECT_DOUBLE_EQ(d.params().seconds, 20.0);
  EXPECT_DOUBLE_EQ(d.params().hold_seconds, 0.5);
  EXPECT_DOUBLE_EQ(d.params().success_rotation, 0.1);
  EXPECT_EQ(d.last_rotation_error(), -1);  // no goal has ended yet
  d.start(s);
  EXPECT_FALSE(same_goal(s.episode().goal(), s.assets().task->default_goal()));
  EXPECT_EQ(d.goals(), 1);
  EXPECT_EQ(d.seconds_on_goal(), 0);
  // An explicit first goal (--goal) is kept.
  const Goal g = s.random_goal();
  d.start(s, g);
  EXPECT_TRUE(same_goal(s.episode().goal(), g));
}

TEST(DemoDriver, GivesUpAGoalAfterTheTimeLimit) {
  Session s(default_assets_dir(), "knob");
  EvalParams p;
  p.seconds = 1.0;
  p.success_rotation = 1e-9;  // never reached
  DemoDriver d(p);
  d.start(s);
  const Goal first = s.episode().goal();
  int steps = 0;
  EXPECT_EQ(run_until_event(s, d, 2.0, &steps), DemoEvent::kTimedOut);
  const double dt = s.episode().sim().dt();
  EXPECT_NEAR(steps * dt, 1.0, dt);
  EXPECT_FALSE(same_goal(s.episode().goal(), first));
  EXPECT_EQ(d.timed_out(), 1);
  EXPECT_EQ(d.reached(), 0);
  EXPECT_EQ(d.goals(), 2);
  EXPECT_EQ(d.seconds_on_goal(), 0);
  EXPECT_EQ(d.last_event(), DemoEvent::kTimedOut);
}

TEST(DemoDriver, MovesOnOnceAGoalIsHeldForTheHoldTime) {
  Session s(default_assets_dir(), "knob");
  EvalParams p;
  p.seconds = 10;
  p.success_rotation = 100;  // always inside
  p.hold_seconds = 0.5;
  DemoDriver d(p);
  d.start(s);
  const Goal first = s.episode().goal();
  int steps = 0;
  EXPECT_EQ(run_until_event(s, d, 2.0, &steps), DemoEvent::kReached);
  // Inside from the first step, held 0.5 s after it.
  const double dt = s.episode().sim().dt();
  EXPECT_NEAR((steps - 1) * dt, 0.5, dt);
  EXPECT_FALSE(same_goal(s.episode().goal(), first));
  EXPECT_EQ(d.reached(), 1);
  EXPECT_EQ(d.timed_out(), 0);
  EXPECT_EQ(d.seconds_held(), 0);
}

// With the task's own thresholds the shipped knob policy reaches real goals: each one was
// inside the eval tolerance when the demo moved on.
TEST(DemoDriver, TheShippedKnobPolicyReachesGoals) {
  Session s(default_assets_dir(), "knob");
  ASSERT_TRUE(s.has_policy()) << s.policy_error();
  DemoDriver d(s);
  d.start(s);
  const EvalParams& p = d.params();
  const int n = static_cast<int>(25.0 / s.episode().sim().dt());
  for (int i = 0; i < n && d.reached() < 2; ++i) {
    const Goal before = s.episode().goal();
    s.step();
    if (d.after_step(s) == DemoEvent::kReached) {
      const ObjectState now = s.episode().sim().object_state();
      EXPECT_TRUE(within_tolerance(*s.assets().task, p, now, before));
      EXPECT_FALSE(same_goal(s.episode().goal(), before));
      // The panel's "previous goal" error is where the reached goal ended.
      EXPECT_DOUBLE_EQ(d.last_rotation_error(), s.assets().task->rotation_error(now, before));
      EXPECT_LE(d.last_rotation_error(), p.success_rotation);
    }
  }
  EXPECT_GE(d.reached(), 2) << d.timed_out() << " timed out";
}

TEST(DemoDriver, AGoalSetByTheUserOrAResetRestartsTheClock) {
  Session s(default_assets_dir(), "knob");
  EvalParams p;
  p.success_rotation = 1e-9;
  DemoDriver d(p);
  d.start(s);
  for (int i = 0; i < 20; ++i) {
    s.step();
    d.after_step(s);
  }
  const double dt = s.episode().sim().dt();
  EXPECT_NEAR(d.seconds_on_goal(), 20 * dt, 1e-9);
  s.set_goal(s.random_goal());
  s.step();
  d.after_step(s);
  EXPECT_NEAR(d.seconds_on_goal(), dt, 1e-9);
  EXPECT_EQ(d.goals(), 1);
  for (int i = 0; i < 5; ++i) {
    s.step();
    d.after_step(s);
  }
  s.reset();
  s.step();
  d.after_step(s);
  EXPECT_NEAR(d.seconds_on_goal(), dt, 1e-9);
}

TEST(DemoDriver, ADroppedBallIsShownThenTheEpisodeRestartsOnANewGoal) {
  Session s(default_assets_dir(), "ball");
  s.set_refine_enabled(false);
  DemoDriver d(s);
  d.start(s);
  const Goal first = s.episode().goal();
  // Gravity along the palm pushes the ball out of the hand.
  dWorldSetGravity(s.episode().sim().ode_handles().world, 40, 40, 0);
  ASSERT_EQ(run_until_event(s, d, 5.0), DemoEvent::kDropped);
  EXPECT_EQ(d.drops(), 1);
  EXPECT_FALSE(same_goal(s.episode().goal(), first));
  // The episode restarted: the clock is back at the start and the stats are clear.
  EXPECT_FALSE(s.episode().stats().dropped);
  EXPECT_LT(s.episode().sim().time(), 1e-9);
}

}  // namespace
}  // namespace fg::viewer
