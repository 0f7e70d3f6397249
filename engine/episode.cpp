#include "engine/episode.h"

#include <algorithm>

namespace fg {

Episode::Episode(const Assets& assets, const Goal& goal)
    : task_(*assets.task),
      sim_(assets.hand, assets.world, *assets.task, assets.start_pose()),
      goal_(goal),
      params_(load_controller_params(assets.task->config())) {
  task_.check_goal(goal_);
  poses_.pose.fill(assets.start_pose());
}

void Episode::set_targets(const JointVector& q) {
  source_ = nullptr;
  sim_.set_targets(q);
}

void Episode::set_action_source(ActionSource source) {
  source_ = std::move(source);
  controller_ = ControllerState{};
  begin_cycle();
}

void Episode::begin_cycle() {
  poses_ = source_(sim_, goal_);
  sim_.set_targets(poses_.pose[static_cast<int>(Phase::kApproach)]);
}

StepStatus Episode::step() {
  const StepStatus status = sim_.step();
  if (status == StepStatus::kResetAfterNaN) {
    // The simulation went back to its start; so do the controller and the statistics.
    stats_ = EpisodeStats{};
    if (source_) {
      controller_ = ControllerState{};
      begin_cycle();
    }
    return status;
  }
  const double quality = sim_.grasp_quality();
  const ObjectState object = sim_.object_state();
  stats_.max_grasp_quality = std::max(stats_.max_grasp_quality, quality);
  if (!stats_.dropped && task_.dropped(object)) {
    stats_.dropped = true;
    stats_.drop_time = sim_.time();
  }
  if (source_) {
    const ControllerInputs in{quality, sim_.joint_velocities().norm(),
                              task_.goal_ratio(object, goal_), sim_.dt()};
    const ControllerEvent e = update_controller(params_, in, controller_);
    if (e.cycle_completed) {
      begin_cycle();
    } else if (e.transitioned) {
      sim_.set_targets(poses_.pose[static_cast<int>(controller_.phase)]);
    }
  }
  return status;
}

void Episode::set_goal(const Goal& goal) {
  task_.check_goal(goal);
  goal_ = goal;
}

void Episode::reset() {
  sim_.restore(sim_.initial_snapshot());
  stats_ = EpisodeStats{};
  if (source_) {
    controller_ = ControllerState{};
    begin_cycle();
  }
}

void Episode::restart_from(const SimSnapshot& s) {
  sim_.restore(s);
  stats_ = EpisodeStats{};
  if (source_) {
    controller_ = ControllerState{};
    begin_cycle();
  }
}

double Episode::task_error() const { return task_.error(sim_.object_state(), goal_); }

}  // namespace fg
