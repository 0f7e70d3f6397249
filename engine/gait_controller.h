#pragma once
// The three-phase mid-level controller (paper §3, §3.1): approach, actuate, release, each
// driving the joints toward its own target pose. Transitions:
//   approach -> actuate  when grasp quality reaches Qbar;
//   actuate  -> release  when grasp quality drops below the floor;
//   release  -> approach when the joints have (almost) stopped — a new cycle;
//   any phase ends when joint speed is small or after max_phase_time.
// When the object is within the task's goal tolerance during actuate or release the hand holds
// in release until the goal moves away, then starts a new cycle.

#include <array>
#include <string>

#include "engine/hand_model.h"
#include "engine/task_config.h"

namespace fg {

/// Controller phase; the integers index the action's three poses.
enum class Phase : int { kApproach = 0, kActuate = 1, kRelease = 2 };

/// Why the last transition happened.
enum class TransitionReason : int {
  kNone = 0,
  kQualityReached,
  kQualityLost,
  kSmallJointSpeed,
  kTimeout,
  kGoalReached,
  kGoalMoved,
};

/// Human-readable names.
const char* phase_name(Phase p);
const char* reason_name(TransitionReason r);

/// The three target poses of an action (paper §3: q0 approach, q1 actuate, q2 release).
struct GaitPoses {
  std::array<JointVector, 3> pose;
};

/// The same three poses, number for number.
inline bool operator==(const GaitPoses& a, const GaitPoses& b) { return a.pose == b.pose; }
/// Some number of the poses differs.
inline bool operator!=(const GaitPoses& a, const GaitPoses& b) { return !(a == b); }

/// Thresholds of the phase machine (task data, "controller" section).
struct ControllerParams {
  /// Qbar: approach ends when Q >= this (paper §3.1).
  double quality_target = 0.3;
  /// Actuation ends when Q < this.
  double quality_floor = 0.1;
  /// "Small joint speed": ||qdot||_2 over the 20 joints below this (rad/s).
  double joint_speed_threshold = 0.3;
  /// The speed test waits this long into a phase, since every phase starts at rest (s).
  double min_phase_time = 0.1;
  /// T: a phase never lasts longer (s).
  double max_phase_time = 0.6;
  /// A held goal is given up (a new cycle starts) beyond this goal ratio, so noise at the
  /// tolerance boundary does not toggle the hold.
  double resume_ratio = 2.0;
  /// The hand holds a goal with its joints where they were when the hold began instead of in
  /// the release pose: fingers left on the object keep a push from turning it away.
  bool hold_in_place = false;
};

/// Reads the "controller" section of a task file (Qbar comes from "grasp.quality_target").
ControllerParams load_controller_params(const TaskConfig& task);

/// Plain state of the phase machine (part of what a rollout saves).
struct ControllerState {
  Phase phase = Phase::kApproach;
  double time_in_phase = 0;
  TransitionReason last_reason = TransitionReason::kNone;
  /// Completed approach–actuate–release cycles.
  int cycles = 0;
  bool holding = false;
};

/// What the machine looks at each step.
struct ControllerInputs {
  double grasp_quality = 0;
  double joint_speed = 0;
  /// Task::goal_ratio: <= 1 at the goal.
  double goal_ratio = 0;
  double dt = 0;
};

/// Result of one update.
struct ControllerEvent {
  bool transitioned = false;
  /// True when a release just ended, i.e. a full cycle completed and a new approach begins.
  bool cycle_completed = false;
};

/// Advances the phase machine by one step; pure function of state and inputs.
ControllerEvent update_controller(const ControllerParams& params, const ControllerInputs& in,
                                  ControllerState& s);

}  // namespace fg
