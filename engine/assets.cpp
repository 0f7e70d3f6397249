#include "engine/assets.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "engine/asset_error.h"

#ifndef FINGERGAIT_SOURCE_ASSETS
#define FINGERGAIT_SOURCE_ASSETS "assets"
#endif

namespace fg {

std::string default_task_name() { return registered_tasks().front().name; }

std::string registered_task_names() {
  std::string out;
  for (const TaskEntry& t : registered_tasks())
    out += (out.empty() ? "" : ", ") + std::string(t.name);
  return out;
}

namespace {

const TaskEntry& task_entry(const std::string& task) {
  for (const TaskEntry& t : registered_tasks()) {
    if (task == t.name) return t;
  }
  throw std::invalid_argument("unknown task \"" + task + "\" (known: " + registered_task_names() +
                              ")");
}

}  // namespace

std::unique_ptr<Task> make_task(TaskConfig config) {
  const TaskEntry& entry = task_entry(config.name);
  return entry.make(std::move(config));
}

Assets load_assets(const std::string& directory, const std::string& task) {
  const TaskEntry& entry = task_entry(task);
  namespace fs = std::filesystem;
  if (!fs::is_directory(directory)) throw AssetError(directory, "", "assets folder does not exist");
  const fs::path dir(directory);
  Assets a;
  a.directory = directory;
  a.hand = load_hand_model((dir / "hand.json").string());
  a.world = load_world_config((dir / "world.json").string());
  a.poses = load_pose_library((dir / "poses.json").string(), a.hand);
  const std::string task_file = (dir / "tasks" / (task + ".json")).string();
  TaskConfig config = load_task_config(task_file);
  if (config.name != task) throw AssetError(task_file, "task", "expected \"" + task + "\"");
  a.task = entry.make(std::move(config));
  // The start pose must exist; report it against the task file that names it.
  try {
    a.start_pose();
  } catch (const std::invalid_argument& e) {
    throw AssetError(task_file, "hand.start_pose", e.what());
  }
  return a;
}

std::string default_assets_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("FINGERGAIT_ASSETS")) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path()) {
      if (fs::is_regular_file(p / "assets" / "hand.json")) return (p / "assets").string();
      if (fs::is_regular_file(p / "share" / "fingergait" / "assets" / "hand.json")) {
        return (p / "share" / "fingergait" / "assets").string();
      }
    }
  }
  return FINGERGAIT_SOURCE_ASSETS;
}

}  // namespace fg
