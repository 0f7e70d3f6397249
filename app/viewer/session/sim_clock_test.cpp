#include "app/viewer/session/sim_clock.h"

#include <gtest/gtest.h>

namespace fg::viewer {
namespace {

constexpr double kDt = 0.017;

int run(SimClock& c, double seconds, int frames) {
  int steps = 0;
  for (int i = 0; i < frames; ++i) steps += c.advance(seconds / frames);
  return steps;
}

TEST(SimClock, RealTimeRunsOneStepPerDtWhateverTheFrameRate) {
  for (int fps : {30, 60, 144}) {
    SimClock c(kDt);
    const int steps = run(c, 2.0, 2 * fps);
    EXPECT_NEAR(steps, 2.0 / kDt, 1.0) << fps << " fps";
    EXPECT_NEAR(c.real_time_factor(), 1.0, 0.05);
  }
}

TEST(SimClock, SpeedLevelsScaleSimulatedTime) {
  SimClock c(kDt);
  c.slower();
  c.slower();
  EXPECT_DOUBLE_EQ(c.speed(), 0.25);
  EXPECT_NEAR(run(c, 4.0, 240), 1.0 / kDt, 1.0);
  for (int i = 0; i < 20; ++i) c.faster();
  EXPECT_DOUBLE_EQ(c.speed(), 4.0);
  for (int i = 0; i < 20; ++i) c.slower();
  EXPECT_DOUBLE_EQ(c.speed(), 1.0 / 16);
  c.set_speed(1.9);
  EXPECT_DOUBLE_EQ(c.speed(), 2.0);
  c.set_speed(-3);
  EXPECT_DOUBLE_EQ(c.speed(), 1.0);
}

TEST(SimClock, PauseAndSingleStep) {
  SimClock c(kDt);
  c.toggle_pause();
  EXPECT_EQ(run(c, 1.0, 60), 0);
  c.request_single_step();
  EXPECT_EQ(c.advance(0.016), 1);
  EXPECT_EQ(c.advance(0.016), 0);
  EXPECT_TRUE(c.paused());
  c.toggle_pause();
  EXPECT_EQ(c.advance(0.010), 0);  // nothing banked from the pause
  EXPECT_EQ(c.advance(0.010), 1);
}

TEST(SimClock, SlowFramesAreCappedAndCounted) {
  SimClock c(kDt, 8);
  c.faster();
  c.faster();  // 4x: a 0.25 s frame wants 58 steps
  EXPECT_EQ(c.advance(0.25), 8);
  EXPECT_EQ(c.dropped_steps(), 58 - 8);
  EXPECT_EQ(c.advance(0.001), 0);  // the backlog was dropped, not carried
}

TEST(SimClock, LockstepRunsOneStepPerFrame) {
  SimClock c(kDt);
  c.set_lockstep(true);
  EXPECT_EQ(c.advance(0.0), 1);
  EXPECT_EQ(c.advance(1.0), 1);
  c.set_paused(true);
  EXPECT_EQ(c.advance(0.1), 0);
}

}  // namespace
}  // namespace fg::viewer
