// Phase machine on scripted inputs: each transition fires for its own reason (paper §3.1).
#include "engine/gait_controller.h"

#include <gtest/gtest.h>

namespace fg {
namespace {

ControllerParams params() {
  ControllerParams p;
  p.quality_target = 0.3;
  p.quality_floor = 0.1;
  p.joint_speed_threshold = 0.3;
  p.min_phase_time = 0.1;
  p.max_phase_time = 0.6;
  p.resume_ratio = 2.0;
  return p;
}

constexpr double kDt = 0.017;

// Steps the machine with constant inputs until it leaves `phase`; returns the steps taken.
int run_until_transition(const ControllerParams& p, ControllerInputs in, ControllerState& s,
                         int limit = 1000) {
  for (int i = 1; i <= limit; ++i) {
    if (update_controller(p, in, s).transitioned) return i;
  }
  return -1;
}

TEST(GaitController, ApproachEndsWhenQualityReached) {
  ControllerState s;
  const ControllerInputs in{0.35, 5.0, 20.0, kDt};
  EXPECT_EQ(run_until_transition(params(), in, s), 1);
  EXPECT_EQ(s.phase, Phase::kActuate);
  EXPECT_EQ(s.last_reason, TransitionReason::kQualityReached);
  EXPECT_EQ(s.time_in_phase, 0.0);
}

TEST(GaitController, ActuateEndsWhenQualityLost) {
  ControllerState s;
  s.phase = Phase::kActuate;
  // Quality stays above the floor (still moving) for 10 steps, then collapses.
  ControllerInputs in{0.5, 5.0, 20.0, kDt};
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(update_controller(params(), in, s).transitioned);
  in.grasp_quality = 0.05;
  EXPECT_TRUE(update_controller(params(), in, s).transitioned);
  EXPECT_EQ(s.phase, Phase::kRelease);
  EXPECT_EQ(s.last_reason, TransitionReason::kQualityLost);
}

TEST(GaitController, SmallJointSpeedEndsAPhaseOnlyAfterMinPhaseTime) {
  ControllerState s;
  s.phase = Phase::kRelease;
  const ControllerInputs still{0.0, 0.01, 20.0, kDt};
  const int steps = run_until_transition(params(), still, s);
  // The first step at or past 0.1 s: ceil(0.1 / 0.017) = 6.
  EXPECT_EQ(steps, 6);
  EXPECT_EQ(s.phase, Phase::kApproach);
  EXPECT_EQ(s.last_reason, TransitionReason::kSmallJointSpeed);
  EXPECT_EQ(s.cycles, 1);
}

TEST(GaitController, EveryPhaseTimesOut) {
  for (Phase start : {Phase::kApproach, Phase::kActuate, Phase::kRelease}) {
    ControllerState s;
    s.phase = start;
    // Moving fast, quality between floor and target: only the time-out can end the phase.
    const ControllerInputs busy{0.2, 5.0, 20.0, kDt};
    const int steps = run_until_transition(params(), busy, s);
    EXPECT_EQ(steps, 36) << phase_name(start);  // first step with t >= 0.6 s: ceil(0.6/0.017)
    EXPECT_EQ(s.last_reason, TransitionReason::kTimeout);
    EXPECT_EQ(static_cast<int>(s.phase), (static_cast<int>(start) + 1) % 3);
  }
}

TEST(GaitController, ReleaseToApproachCountsACycle) {
  ControllerState s;
  const ControllerParams p = params();
  EXPECT_TRUE(update_controller(p, {0.4, 5.0, 20.0, kDt}, s).transitioned);  // -> actuate
  EXPECT_TRUE(update_controller(p, {0.0, 5.0, 20.0, kDt}, s).transitioned);  // -> release
  ControllerEvent e;
  for (int i = 0; i < 100 && !e.transitioned; ++i)
    e = update_controller(p, {0.0, 0.0, 20.0, kDt}, s);
  EXPECT_TRUE(e.cycle_completed);
  EXPECT_EQ(s.cycles, 1);
  EXPECT_EQ(s.phase, Phase::kApproach);
}

TEST(GaitController, HoldsInReleaseAtTheGoalUntilItMoves) {
  ControllerState s;
  s.phase = Phase::kActuate;
  const ControllerParams p = params();
  // At the goal during actuation: lets go (release) and holds there.
  EXPECT_TRUE(update_controller(p, {0.5, 5.0, 0.2, kDt}, s).transitioned);
  EXPECT_TRUE(s.holding);
  EXPECT_EQ(s.phase, Phase::kRelease);
  EXPECT_EQ(s.last_reason, TransitionReason::kGoalReached);
  // No amount of time, stillness or lost quality moves it while within resume_ratio (2).
  for (int i = 0; i < 200; ++i)
    EXPECT_FALSE(update_controller(p, {0.0, 0.0, 1.8, kDt}, s).transitioned);
  EXPECT_EQ(s.phase, Phase::kRelease);
  // The goal moves beyond resume_ratio: a new cycle starts with an approach.
  const ControllerEvent e = update_controller(p, {0.0, 0.0, 10.0, kDt}, s);
  EXPECT_TRUE(e.transitioned);
  EXPECT_TRUE(e.cycle_completed);
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(s.last_reason, TransitionReason::kGoalMoved);
  EXPECT_EQ(s.phase, Phase::kApproach);
}

TEST(GaitController, ReachingTheGoalDuringReleaseHoldsThere) {
  ControllerState s;
  s.phase = Phase::kRelease;
  EXPECT_TRUE(update_controller(params(), {0.0, 5.0, 0.4, kDt}, s).transitioned);
  EXPECT_TRUE(s.holding);
  EXPECT_EQ(s.phase, Phase::kRelease);
}

TEST(GaitController, ApproachDoesNotHold) {
  // The hand must grasp before it can hold; at the goal during approach it keeps approaching.
  ControllerState s;
  EXPECT_FALSE(update_controller(params(), {0.1, 5.0, 0.0, kDt}, s).transitioned);
  EXPECT_FALSE(s.holding);
}

}  // namespace
}  // namespace fg
