#include "app/viewer/view_command.h"

#include <iostream>
#include <memory>
#include <string>

#include "app/viewer/viewer_app.h"
#include "engine/asset_error.h"
#include "engine/assets.h"
#include "engine/goal_text.h"
#include "engine/json_reader.h"

namespace fg::viewer {

namespace {

// The task a policy file was trained for, or "" when the file cannot tell (the policy loader
// then reports what is wrong with it).
std::string policy_task(const std::string& path) {
  try {
    const nlohmann::json doc = JsonReader::parse_file(path);
    if (doc.is_object() && doc.contains("task") && doc["task"].is_string())
      return doc["task"].get<std::string>();
  } catch (const AssetError&) {
  }
  return "";
}

int run_view(ViewOptions o) {
  // `view --policy FILE` without --task opens the task the policy is for; else a goal option
  // names its task.
  if (o.use_policy && !o.policy.empty() && o.task.empty()) o.task = policy_task(o.policy);
  if (o.task.empty()) o.task = o.goal.implied_task();
  // Headless machines must never reach GLFW (docs/engine-notes.md §3). A --policy and a goal are
  // checked first (by run_viewer, which stops before GLFW without a display), so a bad one says so
  // anywhere.
  if (!o.use_policy && !o.goal.given() && !display_available()) return report_no_display();
  return run_viewer(o);
}

}  // namespace

void add_view_command(CLI::App& app, std::function<int()>& action) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand("view", "Open the interactive viewer (needs a display)");
  std::vector<std::string> names;
  for (const TaskEntry& t : registered_tasks()) names.push_back(t.name);
  cmd->add_option("--task", o->task,
                  "Task: " + registered_task_names() + " (default: the last one used)")
      ->check(CLI::IsMember(names));
  cmd->add_option("--assets", o->assets,
                  "Assets folder (hand, poses, tasks); default: the shipped one");
  CLI::Option* policy =
      cmd->add_option("--policy", o->policy,
                      "Drive the hand with this policy file (no value: the task's shipped one); "
                      "refused files are an error. Default: the shipped policy when it loads, "
                      "else the task's fixed cycle")
          ->expected(0, 1);
  cmd->add_option("--screenshot", o->screenshot,
                  "Render --frames frames, one 17 ms physics step each (deterministic), write this "
                  "PNG and exit");
  cmd->add_option("--frames", o->frames,
                  "Frames to run before exiting (default with --screenshot: 60); without "
                  "--screenshot or --record the physics keeps to real time meanwhile")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--record", o->record,
                  "Write a video (one physics step per frame, played at the simulation "
                  "rate) by piping frames to ffmpeg");
  cmd->add_option("--width", o->width, "Window width (px)")->check(CLI::Range(200, 8192));
  cmd->add_option("--height", o->height, "Window height (px)")->check(CLI::Range(150, 8192));
  cmd->add_flag("--profile", o->profile,
                "Print where frame time goes (physics, scene, ImGui), the worst frame and the "
                "real-time factor on exit; runs at speed x1");
  // The same options, help and messages as `fingergait run` (app/cli/goal_options).
  const GoalOptionHelp goal_help = goal_option_help();
  cmd->add_option("--goal", o->goal.angle, goal_help.angle);
  cmd->add_option("--goal-quat", o->goal.quat, goal_help.quat);
  cmd->add_option("--goal-pos", o->goal.pos, goal_help.pos);
  cmd->add_option("--goal-face", o->goal.face, goal_help.face);
  cmd->add_flag("--demo", o->demo,
                "Demo: a random goal at the start and a new one each time the current one is "
                "held for the task's eval hold_seconds, after its eval seconds, or after a drop");
  cmd->add_flag("--no-refine", o->no_refine,
                "Start with the policy's online refinement off (the planner's search, which "
                "blocks each cycle; the panel can turn it back on)");
  cmd->callback([o, &action, policy] {
    o->use_policy = policy->count() > 0;
    action = [o] { return run_view(*o); };
  });
}

std::function<int()> default_action() {
  return [] { return run_view(ViewOptions{}); };
}

}  // namespace fg::viewer
