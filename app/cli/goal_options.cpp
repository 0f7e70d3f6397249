#include "app/cli/goal_options.h"

namespace fg::cli {

void GoalOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--goal", angle, "Knob goal angle (rad, absolute; the dial starts at 0)");
  cmd.add_option("--goal-quat", quat,
                 "Ball goal orientation w,x,y,z (hand frame, rotation from the start)");
  cmd.add_option("--goal-pos", pos,
                 "Ball goal offset x,y,z (m, hand frame, from the start position)");
}

}  // namespace fg::cli
