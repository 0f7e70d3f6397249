#pragma once
// The cycle objective L0 + L1 + L2 + Lg (paper §4.2–4.5), accumulated step by step during a
// rollout. Every term is multiplied by a per-task scale from the task file ("objective"
// section), which brings the terms to the same order of magnitude (paper §4.1).

#include <array>
#include <optional>
#include <string>

#include "engine/gait_controller.h"
#include "engine/hand_model.h"
#include "engine/simulation.h"
#include "engine/task_config.h"

namespace fg {

/// Scales of the terms and the participation mask (task data).
struct ObjectiveParams {
  double approach = 1;        // L0 = max(0, Qbar - Q_T0)
  double task = 1;            // LT: task error after actuation
  double quality = 1;         // LQ: mean over actuation of max(0, Qbar - Q_t)
  double participation = 1;   // LP: per-step finger participation penalty, times dt
  double release_wrench = 1;  // Lw: net wrench on the object during release, times dt
  double value = 1;           // LV = -V(s') (docs/engine-notes.md §1: the paper's sign, corrected)
  double effort = 1;          // Lg effort: ||K (qbar - q)||, times dt
  double back_contact = 1;    // Lg: contacts on the back of fingers, count times dt
  double drop = 1;            // a rollout that drops the object pays this once
  /// p_j: which fingers should push during actuation (index..thumb).
  std::array<bool, kNumFingers> participating{true, true, true, true, true};
  /// epsilon: finger force threshold of LP (N).
  double force_epsilon = 0.1;
};

/// Reads the "objective" section of a task file; throws AssetError naming file and field.
ObjectiveParams load_objective_params(const TaskConfig& task);

/// The scaled terms of one evaluated action; total() is the objective.
struct ObjectiveTerms {
  double approach = 0;
  double task = 0;
  double quality = 0;
  double participation = 0;
  double release_wrench = 0;
  double value = 0;
  double effort = 0;
  double back_contact = 0;
  double drop = 0;

  /// Sum of all terms.
  double total() const;
  /// Names and values in a fixed order, for reports.
  std::array<std::pair<const char*, double>, 9> named() const;
};

/// The terms of one cycle, accumulated step by step as the cycle runs (paper §4.2–4.5).
class ObjectiveAccumulator {
 public:
  /// Scores toward grasp quality `quality_target` (Qbar) on `sim`'s hand and task.
  ObjectiveAccumulator(const ObjectiveParams& weights, double quality_target,
                       const Simulation& sim);
  /// Adds the step just taken in `phase` with grasp quality `quality`: Lg every step, LQ and
  /// LP during actuation, Lw during release.
  void add_step(const Simulation& sim, Phase phase, double quality);
  /// L0 (§4.2): the shortfall of the grasp quality `quality` when the approach ends.
  void score_approach(double quality);
  /// L0 so far (0 until the approach is scored).
  double approach() const { return approach_; }
  /// The scaled terms, given the task error after actuation, whether the object dropped and
  /// V of the end state (none without a value function; ignored after a drop).
  ObjectiveTerms terms(double error_after_actuation, bool dropped,
                       std::optional<double> end_value) const;

 private:
  // A copy: an accumulator may outlive the parameters it was built from.
  ObjectiveParams w_;
  double quality_target_;
  JointVector stiffness_;
  double characteristic_length_;
  double approach_ = 0;
  double quality_shortfall_ = 0;
  int actuation_steps_ = 0;
  double participation_ = 0, release_wrench_ = 0, effort_ = 0, back_ = 0;
};

}  // namespace fg
