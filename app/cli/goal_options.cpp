#include "app/cli/goal_options.h"

namespace fg::cli {

void GoalOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--goal", angle, "Angle goal (knob, jar): rad, absolute; the object starts at 0");
  cmd.add_option("--goal-quat", quat,
                 "Pose goal (ball): orientation w,x,y,z (hand frame, rotation from the start)");
  cmd.add_option("--goal-pos", pos,
                 "Pose goal (ball): offset x,y,z (m, hand frame, from the start position)");
}

}  // namespace fg::cli
