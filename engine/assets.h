#pragma once
// Everything read from an assets folder, and the one explicit list of tasks.

#include <memory>
#include <string>
#include <vector>

#include "engine/hand_model.h"
#include "engine/pose_library.h"
#include "engine/task.h"
#include "engine/world_config.h"

namespace fg {

/// A task the program knows: its name and how to make it from its config file.
struct TaskEntry {
  const char* name;
  /// What its goal is, so goal options can name the task they imply.
  GoalKind goal_kind;
  std::unique_ptr<Task> (*make)(TaskConfig config);
  /// Whether a goal can name one of its object's faces (Task::face_count), so --goal-face can
  /// name the task it implies.
  bool has_faces = false;
};

/// The registered tasks, in menu order (knob, ball, jar, box).
const std::vector<TaskEntry>& registered_tasks();

/// The task commands use when none is given: the first registered one.
std::string default_task_name();

/// Comma-separated names of the registered tasks.
std::string registered_task_names();

/// The registered task named by `config` made from it; throws std::invalid_argument naming the
/// known tasks for another name.
std::unique_ptr<Task> make_task(TaskConfig config);

/// Hand, world, poses and one task, read from an assets folder.
struct Assets {
  std::string directory;
  HandModel hand;
  WorldConfig world;
  PoseLibrary poses;
  std::unique_ptr<Task> task;

  /// The task's start pose from the pose library.
  const JointVector& start_pose() const { return poses.get(task->config().start_pose); }
};

/// Reads hand.json, world.json, poses.json and tasks/<task>.json from `directory`. Throws
/// AssetError (bad file) or std::invalid_argument (unknown task name).
Assets load_assets(const std::string& directory, const std::string& task);

/// The assets folder to use when none is given: $FINGERGAIT_ASSETS, else assets/ beside or
/// above the running binary, else the source tree's assets/.
std::string default_assets_dir();

}  // namespace fg
