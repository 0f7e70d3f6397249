#include "engine/cycle_runner.h"

namespace fg {

CycleRunner::CycleRunner(Simulation& sim, const ControllerParams& params)
    : sim_(sim), params_(params) {}

void CycleRunner::begin_cycle(const GaitPoses& poses) {
  poses_ = poses;
  sim_.set_targets(poses_.pose[static_cast<int>(Phase::kApproach)]);
}

CycleStep CycleRunner::advance() {
  CycleStep s;
  s.phase = controller_.phase;
  s.status = sim_.step();
  if (s.status == StepStatus::kResetAfterNaN) return s;
  s.quality = sim_.grasp_quality();
  s.object = sim_.object_state();
  return s;
}

ControllerEvent CycleRunner::update(const CycleStep& step, const Goal& goal) {
  const ControllerInputs in{step.quality, sim_.joint_velocities().norm(),
                            sim_.task().goal_ratio(step.object, goal), sim_.dt()};
  const ControllerEvent e = update_controller(params_, in, controller_);
  // Holding is entered by a transition to release, whose pose the hand then keeps.
  if (e.transitioned && !e.cycle_completed) {
    if (controller_.holding && params_.hold_in_place)
      sim_.set_targets(sim_.joint_angles());
    else
      sim_.set_targets(poses_.pose[static_cast<int>(controller_.phase)]);
  }
  return e;
}

}  // namespace fg
