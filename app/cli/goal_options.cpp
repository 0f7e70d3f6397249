#include "app/cli/goal_options.h"

namespace fg::cli {

void GoalOptions::add_to(CLI::App& cmd) {
  const GoalOptionHelp help = goal_option_help();
  cmd.add_option("--goal", angle, help.angle);
  cmd.add_option("--goal-quat", quat, help.quat);
  cmd.add_option("--goal-pos", pos, help.pos);
  cmd.add_option("--goal-face", face, help.face);
}

}  // namespace fg::cli
