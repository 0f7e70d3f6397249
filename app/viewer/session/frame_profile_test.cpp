// What `fingergait view --profile` prints beside the averages: the worst frame after the
// warm-up and the real-time factor of the whole run.
#include "app/viewer/session/frame_profile.h"

#include <sstream>

#include <gtest/gtest.h>

namespace fg::viewer {
namespace {

FrameTimes frame(double total, int steps) {
  FrameTimes t;
  t.total = total;
  t.physics = total / 2;
  t.steps = steps;
  return t;
}

TEST(FrameProfile, TheWorstFrameSkipsTheWarmUp) {
  FrameProfile p;
  p.add(frame(500, 0));  // shader compilation
  for (int i = 1; i < FrameProfile::kWarmupFrames; ++i) p.add(frame(10, 1));
  EXPECT_EQ(p.worst_frame(), -1);
  p.add(frame(12, 1));
  p.add(frame(40, 8));
  p.add(frame(11, 1));
  EXPECT_EQ(p.worst_frame(), FrameProfile::kWarmupFrames + 1);
  EXPECT_DOUBLE_EQ(p.worst().total, 40);
  EXPECT_EQ(p.worst().steps, 8);
}

TEST(FrameProfile, PrintsTheWorstFrameAndTheRealTimeFactor) {
  FrameProfile p;
  for (int i = 0; i < 20; ++i) p.add(frame(i == 15 ? 23.4 : 16.7, 1));
  RunTotals run;
  run.sim_seconds = 9.8;
  run.wall_seconds = 10.0;
  EXPECT_DOUBLE_EQ(real_time_factor(run), 0.98);
  std::ostringstream out;
  p.print(out, 1280, 720, run);
  const std::string s = out.str();
  EXPECT_NE(s.find("\nworst frame 23.4 ms (frame 15:"), std::string::npos) << s;
  EXPECT_NE(s.find("\nreal-time factor 0.98\n"), std::string::npos) << s;
  EXPECT_EQ(real_time_factor(RunTotals{}), 0);
}

}  // namespace
}  // namespace fg::viewer
