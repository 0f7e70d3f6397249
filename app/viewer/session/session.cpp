#include "app/viewer/session/session.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "app/viewer/session/scene.h"
#include "engine/asset_error.h"
#include "policy/acting/policy_controller.h"
#include "policy/core/pose_basis.h"
#include "policy/learning/learning_setup.h"
#include "policy/task_sections.h"

namespace fg::viewer {

namespace fs = std::filesystem;

namespace {

std::unique_ptr<Assets> load(const std::string& dir, const std::string& task) {
  return std::make_unique<Assets>(load_assets(dir, task));
}

std::vector<std::string> list_policies(const std::string& assets_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(assets_dir) / "policies", ec)) {
    // Policies are JSON files; training leaves curves and checkpoints beside them.
    const std::string name = e.path().filename().string();
    const bool json =
        e.path().extension() == ".json" && name.find(".checkpoint.") == std::string::npos;
    if (e.is_regular_file(ec) && name[0] != '.' && json) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The cycle the optimiser starts from (the task's optimizer.initial_poses), decoded like an
// action: what runs when no policy does.
GaitPoses fixed_cycle_of(const Assets& assets, const TaskSections& sections) {
  const LearningSetup setup = make_learning_setup(assets, sections);
  return decode_action(setup.basis, assets.hand, setup.initial_action);
}

}  // namespace

Session::Session(const std::string& assets_dir, const std::string& task, PlannerClock clock)
    : assets_(load(assets_dir, task)),
      // Every section now, so a bad one is reported as the viewer starts or switches task.
      sections_(load_task_sections(assets_->task->config())),
      episode_(
          std::make_unique<Episode>(*assets_, assets_->task->default_goal(), sections_.controller)),
      fixed_cycle_(fixed_cycle_of(*assets_, sections_)),
      refine_params_(sections_.refine),
      clock_(clock),
      gizmo_(gizmo_frame(episode_->sim())),
      policy_files_(list_policies(assets_dir)) {
  use_fixed_cycle();
  const std::string shipped = shipped_policy_path(*assets_);
  if (fs::exists(shipped)) {
    load_policy(shipped);
  } else {
    const std::string& name = assets_->task->name();
    policy_error_ = AssetError(shipped, "",
                               "no shipped policy for task " + name +
                                   "; train one with `fingergait train --task " + name + " --out " +
                                   shipped + "`")
                        .what();
  }
}

bool Session::load_policy(const std::string& path) {
  try {
    use_policy(load_policy_file(path, *assets_, sections_), path);
  } catch (const std::exception& e) {
    // AssetError for bad files; anything else (e.g. out of memory) is refused the same way.
    policy_error_ = e.what();
    return false;
  }
  return true;
}

void Session::use_policy(PolicyFile policy, const std::string& path) {
  // The new source goes in before the old file it may point into goes away.
  auto next = std::make_unique<PolicyFile>(std::move(policy));
  episode_->set_action_source(source_for(*next));
  policy_ = std::move(next);
  policy_path_ = path;
  driver_label_ = fs::path(path).filename().string();
  policy_error_.clear();
}

ActionSource Session::source_for(const PolicyFile& policy) {
  driver_.reset();
  if (!refine_enabled()) return policy_action_source(policy, assets_->hand);
  // The render loop never waits for the planner: it hands over what it has at each cycle
  // boundary, and one core stays with rendering and physics.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  driver_ = std::make_unique<PolicyDriver>(*assets_, sections_, policy, refine_params_, clock_,
                                           std::max(1, cores - 1));
  return driver_->source();
}

void Session::set_goal(const Goal& g) {
  episode_->set_goal(g);
  if (driver_) driver_->goal_changed(g);
}

void Session::set_refine_enabled(bool on) {
  if (on == refine_enabled_) return;
  refine_enabled_ = on;
  if (policy_) episode_->set_action_source(source_for(*policy_));
}

void Session::use_fixed_cycle() {
  episode_->set_action_source(
      [poses = fixed_cycle_](const Simulation&, const Goal&) { return poses; });
  driver_.reset();
  policy_.reset();
  policy_path_.clear();
  driver_label_ = kFixedCycleLabel;
  policy_error_.clear();  // chosen, so no longer a fallback needing an explanation
}

bool Session::begin_pull(const Ray& ray) {
  const Simulation& sim = episode_->sim();
  std::optional<ObjectPull> p = start_pull(ray, pull_object(sim.task()), sim.object_pose());
  if (!p) return false;
  // Only what can be seen is grabbed: not through a finger or the palm in front of the object.
  const std::optional<Eigen::Vector3d> first = pick_surface(*episode_, ray);
  if (first && (*first - ray.origin).norm() < (p->target - ray.origin).norm() - 1e-6) return false;
  pull_ = *p;
  return true;
}

void Session::pull_to(const Ray& ray) {
  if (pull_) move_pull(*pull_, ray);
}

void Session::step() {
  // The pull acts during this step; the controller then reacts to where the object went, as
  // it would to any push.
  pull_force_ = pull_ ? apply_pull(episode_->sim(), *pull_) : Eigen::Vector3d::Zero();
  episode_->step();
  const Simulation& sim = episode_->sim();
  history_.push_back(Sample{sim.time(), sim.grasp_quality(), episode_->controller().phase});
  while (!history_.empty() && history_.front().time < sim.time() - kHistorySeconds)
    history_.pop_front();
}

void Session::reset() {
  end_pull();
  pull_force_.setZero();
  episode_->reset();
  history_.clear();
}

void Session::refresh_policy_files() { policy_files_ = list_policies(assets_->directory); }

std::string Session::policy_file_path(const std::string& name) const {
  return (fs::path(assets_->directory) / "policies" / name).string();
}

}  // namespace fg::viewer
