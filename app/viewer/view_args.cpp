#include "app/viewer/view_args.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "engine/asset_error.h"

namespace fg::viewer {

std::string GoalArgs::implied_task() const {
  if (!quat.empty() || !pos.empty()) return "ball";
  return angle ? "knob" : "";
}

std::vector<double> parse_numbers(const std::string& text, size_t n, const std::string& option) {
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

Goal resolve_goal(const GoalArgs& args, const Task& task) {
  const bool knob = task.config().object_kind == ObjectKind::kHingedCylinder;
  if (knob && (!args.quat.empty() || !args.pos.empty())) {
    throw std::invalid_argument(
        "--goal-quat/--goal-pos apply to the ball task; use --goal ANGLE for the knob");
  }
  if (!knob && args.angle)
    throw std::invalid_argument(
        "--goal applies to the knob task; use --goal-quat/--goal-pos for the ball");
  Goal g = task.default_goal();
  if (args.angle) g.angle = *args.angle;
  // Like `run`: an explicit ball goal leaves the part not given at the start (identity, zero).
  if (!args.quat.empty()) {
    const auto q = parse_numbers(args.quat, 4, "--goal-quat");
    const Eigen::Quaterniond r(q[0], q[1], q[2], q[3]);
    if (r.norm() < 1e-9) throw std::invalid_argument("--goal-quat: expected a non-zero quaternion");
    g.rotation = r.normalized();
  } else if (!knob && args.given()) {
    g.rotation = Eigen::Quaterniond::Identity();
  }
  if (!args.pos.empty()) {
    const auto p = parse_numbers(args.pos, 3, "--goal-pos");
    g.offset = Eigen::Vector3d(p[0], p[1], p[2]);
  } else if (!knob && args.given()) {
    g.offset.setZero();
  }
  task.check_goal(g);
  return g;
}

PolicyFile load_view_policy(const std::string& path, const Assets& assets) {
  const std::string file = path.empty() ? shipped_policy_path(assets) : path;
  if (path.empty() && !std::filesystem::exists(file)) {
    throw AssetError(file, "",
                     "no shipped policy for task " + assets.task->name() +
                         "; train one with `fingergait train --task " + assets.task->name() +
                         " --out " + file + "`");
  }
  return load_policy_file(file, assets);
}

}  // namespace fg::viewer
