#pragma once
// One loaded task as the viewer runs it: assets, episode, what drives the gait controller (a
// policy file, or the task's fixed cycle when there is none), the goal gizmo and the recent
// history the panel plots. Switching task builds a new Session.

#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "app/viewer/interaction/goal_gizmo.h"
#include "app/viewer/interaction/object_spring.h"
#include "engine/assets.h"
#include "engine/episode.h"
#include "policy/acting/online_refinement.h"
#include "policy/acting/policy_driver.h"
#include "policy/formats/policy_file.h"
#include "policy/task_sections.h"

namespace fg::viewer {

/// One physics step's figures for the plots.
struct Sample {
  double time = 0;
  double quality = 0;
  Phase phase = Phase::kApproach;
};

/// A task loaded and running.
class Session {
 public:
  /// Seconds of history kept for the plots.
  static constexpr double kHistorySeconds = 5.0;
  /// What the panel calls the driver when no policy runs.
  static constexpr const char* kFixedCycleLabel = "fixed cycle (no policy)";

  /// Loads `task` from `assets_dir` (throws AssetError / std::invalid_argument) and starts an
  /// episode at the task's default goal, driven by the task's shipped policy when it exists and
  /// loads, else by the fixed cycle (policy_error() then says why).
  /// `clock` paces the planner: the wall clock when a person watches, budgeted (deterministic,
  /// the caller waits) for screenshots and videos.
  Session(const std::string& assets_dir, const std::string& task,
          PlannerClock clock = PlannerClock::kWallClock);

  /// One physics step of the episode (controller included), recorded in the history.
  void step();
  /// Episode, controller and history back to the start (a pull ends); the goal and the driver
  /// stay.
  void reset();
  /// Starts pulling the object with a spring (Ctrl+right-drag) at the point where `ray` first
  /// meets it; false, and nothing changes, when it misses or the hand is in front.
  bool begin_pull(const Ray& ray);
  /// Moves the pull's target to where `ray` crosses its plane (no-op when not pulling).
  void pull_to(const Ray& ray);
  /// Lets go; the controller carries on from wherever the object is.
  void end_pull() { pull_.reset(); }
  /// The pull in progress, or nullptr.
  const ObjectPull* pull() const { return pull_ ? &*pull_ : nullptr; }
  /// The pull's force during the last step (N, world frame; zero when not pulling).
  const Eigen::Vector3d& pull_force() const { return pull_force_; }
  /// Sets the goal (throws std::invalid_argument when out of range); a policy sees it at the
  /// start of its next cycle, a plan in flight restarts for it.
  void set_goal(const Goal& g);
  /// A goal drawn from the task's range (the viewer's own seeded generator).
  Goal random_goal() { return assets_->task->sample_goal(rng_); }

  /// Loads the policy file at `path` and drives the hand with it, starting a new cycle from
  /// the current state. When it is refused (missing, corrupt, other task or assets) the current
  /// driver keeps running, policy_error() holds the one-line message and this returns false.
  bool load_policy(const std::string& path);
  /// Drives the hand with an already loaded policy (`path` names it).
  void use_policy(PolicyFile policy, const std::string& path);
  /// Drives the hand with the fixed cycle: the task's initial action, every cycle (clears
  /// policy_error()).
  void use_fixed_cycle();

  /// True when the task's "refine" section asks for online refinement of policy actions.
  bool can_refine() const { return refining(refine_params_); }
  /// Whether a policy's actions are refined online (on by default where the task asks for it):
  /// the pipelined planner searches the next cycle on worker threads while this one runs.
  bool refine_enabled() const { return can_refine() && refine_enabled_; }
  /// The task's refinement budget.
  const RefineParams& refine_params() const { return refine_params_; }
  /// Turns online refinement on or off; a running policy starts a new cycle with it.
  void set_refine_enabled(bool on);
  /// The planner refining the running policy's actions, or nullptr.
  const CyclePlanner* planner() const { return driver_ ? driver_->planner() : nullptr; }
  /// True while a policy (not the fixed cycle) drives the hand.
  bool has_policy() const { return policy_ != nullptr; }
  /// The running policy, or nullptr.
  const PolicyFile* policy() const { return policy_.get(); }
  /// Path of the running policy file, or "".
  const std::string& policy_path() const { return policy_path_; }
  /// The running policy's file name, or kFixedCycleLabel.
  const std::string& driver_label() const { return driver_label_; }
  /// Why the last policy load failed (one line), or "" once a policy loaded or the fixed cycle
  /// was chosen.
  const std::string& policy_error() const { return policy_error_; }
  /// The three poses of the fixed cycle.
  const GaitPoses& fixed_cycle() const { return fixed_cycle_; }

  /// The parts of the session (the episode and gizmo are edited by the app).
  const Assets& assets() const { return *assets_; }
  /// The task file's typed sections, read once as the task loaded.
  const TaskSections& sections() const { return sections_; }
  Episode& episode() { return *episode_; }
  const Episode& episode() const { return *episode_; }
  const GoalGizmo& gizmo() const { return gizmo_; }
  GoalGizmo& gizmo() { return gizmo_; }
  /// Samples of the last kHistorySeconds, oldest first.
  const std::deque<Sample>& history() const { return history_; }
  /// Policy files found in <assets>/policies/ (sorted file names) when last listed.
  const std::vector<std::string>& policy_files() const { return policy_files_; }
  /// Lists <assets>/policies/ again (training may have written a policy since).
  void refresh_policy_files();
  /// Full path of a name from policy_files().
  std::string policy_file_path(const std::string& name) const;

 private:
  // Episode and Simulation keep references into the assets, the policy source into the policy
  // file: all live on the heap, fixed.
  std::unique_ptr<Assets> assets_;
  // Read with the assets (a bad section fails the session at start); the rest of the session
  // takes its settings from here, never from the task file's document.
  TaskSections sections_;
  std::unique_ptr<Episode> episode_;
  GaitPoses fixed_cycle_;
  std::unique_ptr<PolicyFile> policy_;
  // Online refinement: a planner for the running policy (its threads leave a core to
  // rendering and physics), built when a refined policy runs.
  RefineParams refine_params_;
  bool refine_enabled_ = true;
  PlannerClock clock_;
  std::unique_ptr<PolicyDriver> driver_;
  std::string policy_path_;
  std::string driver_label_ = kFixedCycleLabel;
  std::string policy_error_;
  GoalGizmo gizmo_;
  std::optional<ObjectPull> pull_;
  Eigen::Vector3d pull_force_ = Eigen::Vector3d::Zero();
  std::deque<Sample> history_;
  std::vector<std::string> policy_files_;
  std::mt19937_64 rng_{20120605};

  // The action source of `policy`: refined when enabled, else the stored actions as is.
  ActionSource source_for(const PolicyFile& policy);
};

}  // namespace fg::viewer
