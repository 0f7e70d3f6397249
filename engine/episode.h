#pragma once
// The loop both front ends (headless CLI and viewer) run: one simulation, one goal, the gait
// controller (or fixed PD targets), and the running figures a user watches (task error, best
// grasp quality, whether the object dropped).

#include <functional>

#include "engine/assets.h"
#include "engine/cycle_runner.h"
#include "engine/gait_controller.h"
#include "engine/simulation.h"

namespace fg {

/// Running figures of an episode.
struct EpisodeStats {
  double max_grasp_quality = 0;
  /// True once the object has left the hand (stays true).
  bool dropped = false;
  /// Simulated time at which the object was first seen dropped (s), or -1.
  double drop_time = -1;
};

/// Chooses the three poses of the next cycle from the current state (a policy, or a fixed
/// action); called at the start of every approach.
using ActionSource = std::function<GaitPoses(const Simulation& sim, const Goal& goal)>;

/// A simulation with a goal, a controller and running statistics.
class Episode {
 public:
  /// Starts at the task's start state with the given goal (checked against the task's range),
  /// holding the start pose until targets or an action source are given.
  /// The controller's settings are the task file's "controller" section.
  Episode(const Assets& assets, const Goal& goal, const ControllerParams& controller);
  /// As above, reading the "controller" section from the task file itself: engine/ cannot see
  /// the typed sections the front ends load once (policy/task_sections.h depends on engine/,
  /// not the other way), so this overload serves callers that hold only the assets (library
  /// code, tests).
  Episode(const Assets& assets, const Goal& goal);

  /// Holds fixed PD targets from now on (the controller stops).
  void set_targets(const JointVector& q);
  /// Runs the gait controller, asking `source` for the poses at the start of each cycle.
  void set_action_source(ActionSource source);
  /// One physics step, then the controller and the statistics.
  StepStatus step();
  /// Changes the goal (checked); the controller sees it at its next step, a policy at its next
  /// cycle.
  void set_goal(const Goal& goal);
  /// Back to the start state; statistics and controller cleared.
  void reset();
  /// Continues from `s` at the start of a new cycle (statistics and controller cleared), e.g.
  /// to predict where a cycle will end.
  void restart_from(const SimSnapshot& s);

  const Goal& goal() const { return goal_; }
  /// Task error L_T of the current state.
  double task_error() const;
  const EpisodeStats& stats() const { return stats_; }
  /// True while the gait controller drives the hand.
  bool controller_active() const { return static_cast<bool>(source_); }
  const ControllerState& controller() const { return runner_.controller(); }
  const ControllerParams& controller_params() const { return runner_.params(); }
  /// The poses of the current cycle.
  const GaitPoses& current_poses() const { return runner_.poses(); }
  Simulation& sim() { return sim_; }
  const Simulation& sim() const { return sim_; }
  const Task& task() const { return task_; }

 private:
  void begin_cycle();
  /// Updates the statistics from a step's grasp quality and object state.
  void record(double quality, const ObjectState& object);

  const Task& task_;
  Simulation sim_;
  Goal goal_;
  EpisodeStats stats_;
  CycleRunner runner_;
  ActionSource source_;
};

}  // namespace fg
