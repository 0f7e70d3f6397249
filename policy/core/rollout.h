#pragma once
// One controller cycle simulated from a saved state (paper §4.1: "CMA-ES is performed over
// one complete cycle of the state machine"), with the objective accumulated as it runs.

#include <array>
#include <functional>

#include "engine/gait_controller.h"
#include "engine/simulation.h"
#include "policy/core/objective.h"
#include "policy/core/pose_basis.h"

namespace fg {

/// V(s') of the state a cycle ends in; empty means V = 0 (no value function yet).
using ValueFunction = std::function<double(const Simulation& sim, const Goal& goal)>;

/// Everything a rollout needs besides the simulation and the action.
struct RolloutSettings {
  ControllerParams controller;
  ObjectiveParams objective;
  ValueFunction value;
  /// A cycle that reaches the goal is simulated this much longer (s) with the hand holding,
  /// and scored by where the object is then: a flick through the goal must not score as a hold.
  /// Other cycles of a task that can drop look this far ahead for a drop (a flung ball).
  double hold_check_seconds = 0;
};

/// Outcome of one cycle.
struct RolloutResult {
  double objective = 0;
  ObjectiveTerms terms;
  bool dropped = false;
  /// Approach reached Qbar.
  bool reached_quality = false;
  /// The goal was reached and was still within tolerance after the hold check.
  bool holding = false;
  int steps = 0;
  /// Duration of each phase (s) and why each ended.
  std::array<double, 3> phase_time{};
  std::array<TransitionReason, 3> phase_end{};
  /// Task error at the start, after actuation and at the end.
  double error_before = 0;
  double error_after_actuation = 0;
  double error_after = 0;
  ObjectState object_before;
  ObjectState object_after_actuation;
  ObjectState object_after;
};

/// Restores `start`, runs one approach–actuate–release cycle toward `goal` with the three
/// poses, and scores it. Ends early when the object drops or the goal is reached. The
/// simulation is left at the cycle's end state; nothing is allocated per step.
RolloutResult run_cycle(Simulation& sim, const SimSnapshot& start, const Goal& goal,
                        const GaitPoses& poses, const RolloutSettings& settings);

}  // namespace fg
