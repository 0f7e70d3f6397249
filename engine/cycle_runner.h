#pragma once
// The one loop of the gait machine (paper §3): step the simulation, feed the grasp quality,
// joint speed and goal ratio to the controller, and retarget the hand when the phase changes.
// Episode (playback in run, eval and the viewer) and run_cycle (training rollouts) both step
// through it, so what is trained is what is played.

#include "engine/gait_controller.h"
#include "engine/simulation.h"

namespace fg {

/// What one physics step produced, before the controller has seen it.
struct CycleStep {
  StepStatus status = StepStatus::kOk;
  /// The phase the step ran in.
  Phase phase = Phase::kApproach;
  /// Grasp quality of the step's contacts and the object's state after it.
  double quality = 0;
  ObjectState object;
};

/// Runs approach–actuate–release cycles of given poses on a simulation.
class CycleRunner {
 public:
  /// Drives `sim` (which must outlive the runner) with the controller `params`.
  CycleRunner(Simulation& sim, const ControllerParams& params);

  /// Starts a cycle of `poses`: the hand's targets become the approach pose. The controller's
  /// state (its cycle count) carries on.
  void begin_cycle(const GaitPoses& poses);
  /// Clears the controller's state (a new episode, or after a NaN reset).
  void reset_controller() { controller_ = ControllerState{}; }
  /// One physics step and what it produced; after a NaN reset only `status` is meaningful.
  CycleStep advance();
  /// Feeds `step` to the controller and, on a phase change within the cycle (holding
  /// included), retargets the hand to the new phase's pose. On a completed cycle the targets
  /// stay: the caller begins the next cycle.
  ControllerEvent update(const CycleStep& step, const Goal& goal);

  const ControllerState& controller() const { return controller_; }
  const ControllerParams& params() const { return params_; }
  /// The poses of the current cycle.
  const GaitPoses& poses() const { return poses_; }

 private:
  Simulation& sim_;
  ControllerParams params_;
  ControllerState controller_;
  GaitPoses poses_;
};

}  // namespace fg
