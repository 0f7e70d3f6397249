// The one list of tasks: a new task is its file pair in this folder, its data in
// assets/tasks/<name>.json, and one line here.

#include "engine/assets.h"
#include "engine/tasks/ball.h"
#include "engine/tasks/box.h"
#include "engine/tasks/jar.h"
#include "engine/tasks/knob.h"

namespace fg {

namespace {

template <class T>
std::unique_ptr<Task> make_task(TaskConfig config) {
  return std::make_unique<T>(std::move(config));
}

}  // namespace

const std::vector<TaskEntry>& registered_tasks() {
  static const std::vector<TaskEntry> tasks = {
      {"knob", GoalKind::kAngle, &make_task<KnobTask>},
      {"ball", GoalKind::kPose, &make_task<BallTask>},
      {"jar", GoalKind::kAngle, &make_task<JarTask>},
      {"box", GoalKind::kPose, &make_task<BoxTask>, /*has_faces=*/true},
  };
  return tasks;
}

}  // namespace fg
