#include "engine/goal_text.h"

#include <cctype>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "engine/assets.h"

namespace fg {

std::vector<double> parse_number_list(const std::string& text, size_t n,
                                      const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(v)) {
      throw std::invalid_argument(option + ": \"" + item + "\" is not a finite number");
    }
    out.push_back(v);
  }
  if (out.size() != n) {
    throw std::invalid_argument(option + ": expected " + std::to_string(n) +
                                " comma-separated numbers, got " + std::to_string(out.size()));
  }
  return out;
}

namespace {

// The registered tasks whose goal is of this kind, as "a, b".
std::string tasks_of(GoalKind kind) {
  std::string out;
  for (const TaskEntry& t : registered_tasks()) {
    if (t.goal_kind == kind) out += (out.empty() ? "" : ", ") + std::string(t.name);
  }
  return out;
}

// The first registered task whose goal is of this kind (the options name a kind of goal).
std::string first_task_of(GoalKind kind) {
  for (const TaskEntry& t : registered_tasks()) {
    if (t.goal_kind == kind) return t.name;
  }
  return "";
}

// The registered tasks whose goals can name a face, as "a, b".
std::string tasks_with_faces() {
  std::string out;
  for (const TaskEntry& t : registered_tasks()) {
    if (t.has_faces) out += (out.empty() ? "" : ", ") + std::string(t.name);
  }
  return out;
}

}  // namespace

GoalOptionHelp goal_option_help() {
  const std::string angle_tasks = tasks_of(GoalKind::kAngle);
  const std::string pose_tasks = tasks_of(GoalKind::kPose);
  return {
      "Angle goal (" + angle_tasks + "): rad, absolute; the object starts at 0",
      "Pose goal (" + pose_tasks + "): orientation w,x,y,z (hand frame, rotation from the start)",
      "Pose goal (" + pose_tasks + "): offset x,y,z (m, hand frame, from the start position)",
      "Pose goal (" + tasks_with_faces() +
          "): turn face N (1-6, numbered as on a die) toward the viewer (the task file's "
          "goal.view_direction)"};
}

std::string GoalText::implied_task() const {
  if (face) {
    const std::string faces = tasks_with_faces();
    return faces.substr(0, faces.find(','));
  }
  if (!quat.empty() || !pos.empty()) return first_task_of(GoalKind::kPose);
  return angle ? first_task_of(GoalKind::kAngle) : "";
}

Goal GoalText::resolve(const Task& task, std::optional<uint64_t> random_seed) const {
  const bool angle_goal = task.goal_kind() == GoalKind::kAngle;
  if (face && task.face_count() == 0)
    throw std::invalid_argument("--goal-face applies to tasks whose object has numbered faces (" +
                                tasks_with_faces() + "); the " + task.name() + " has none");
  if (face && !quat.empty())
    throw std::invalid_argument("--goal-face and --goal-quat both give the orientation: give one");
  if (angle_goal && (!quat.empty() || !pos.empty())) {
    throw std::invalid_argument("--goal-quat/--goal-pos apply to tasks with a pose goal (" +
                                tasks_of(GoalKind::kPose) + "); use --goal ANGLE for the " +
                                task.name());
  }
  if (!angle_goal && angle)
    throw std::invalid_argument("--goal applies to tasks with an angle goal (" +
                                tasks_of(GoalKind::kAngle) +
                                "); use --goal-quat/--goal-pos for the " + task.name());
  Goal g = task.default_goal();
  if (!given() && random_seed) {
    std::mt19937_64 rng(*random_seed);
    g = task.sample_goal(rng);
  }
  if (angle) g.angle = *angle;
  if (face) {
    try {
      g.rotation = task.face_goal(*face).rotation;
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--goal-face: ") + e.what());
    }
  } else if (!quat.empty()) {
    const auto q = parse_number_list(quat, 4, "--goal-quat");
    const Eigen::Quaterniond r(q[0], q[1], q[2], q[3]);
    if (r.norm() < kMinDirectionNorm)
      throw std::invalid_argument("--goal-quat: expected a non-zero quaternion");
    g.rotation = r.normalized();
  } else if (!angle_goal && given()) {
    g.rotation = Eigen::Quaterniond::Identity();
  }
  if (!pos.empty()) {
    const auto p = parse_number_list(pos, 3, "--goal-pos");
    g.offset = Eigen::Vector3d(p[0], p[1], p[2]);
  } else if (!angle_goal && given()) {
    g.offset.setZero();
  }
  task.check_goal(g);
  return g;
}

}  // namespace fg
