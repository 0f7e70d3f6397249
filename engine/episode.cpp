#include "engine/episode.h"

#include <algorithm>

namespace fg {

Episode::Episode(const Assets& assets, const Goal& goal)
    : Episode(assets, goal, load_controller_params(assets.task->config())) {}

Episode::Episode(const Assets& assets, const Goal& goal, const ControllerParams& controller)
    : task_(*assets.task),
      sim_(assets.hand, assets.world, *assets.task, assets.start_pose()),
      goal_(goal),
      runner_(sim_, controller) {
  task_.check_goal(goal_);
  GaitPoses hold;
  hold.pose.fill(assets.start_pose());
  runner_.begin_cycle(hold);
}

void Episode::set_targets(const JointVector& q) {
  source_ = nullptr;
  sim_.set_targets(q);
}

void Episode::set_action_source(ActionSource source) {
  source_ = std::move(source);
  runner_.reset_controller();
  begin_cycle();
}

void Episode::begin_cycle() { runner_.begin_cycle(source_(sim_, goal_)); }

StepStatus Episode::step() {
  if (!source_) {
    const StepStatus status = sim_.step();
    if (status == StepStatus::kResetAfterNaN) {
      stats_ = EpisodeStats{};
      return status;
    }
    record(sim_.grasp_quality(), sim_.object_state());
    return status;
  }
  const CycleStep step = runner_.advance();
  if (step.status == StepStatus::kResetAfterNaN) {
    // The simulation went back to its start; so do the controller and the statistics.
    stats_ = EpisodeStats{};
    runner_.reset_controller();
    begin_cycle();
    return step.status;
  }
  record(step.quality, step.object);
  if (runner_.update(step, goal_).cycle_completed) begin_cycle();
  return step.status;
}

void Episode::record(double quality, const ObjectState& object) {
  stats_.max_grasp_quality = std::max(stats_.max_grasp_quality, quality);
  if (!stats_.dropped && task_.dropped(object)) {
    stats_.dropped = true;
    stats_.drop_time = sim_.time();
  }
}

void Episode::set_goal(const Goal& goal) {
  task_.check_goal(goal);
  goal_ = goal;
}

void Episode::reset() {
  sim_.restore(sim_.initial_snapshot());
  stats_ = EpisodeStats{};
  if (source_) {
    runner_.reset_controller();
    begin_cycle();
  }
}

void Episode::restart_from(const SimSnapshot& s) {
  sim_.restore(s);
  stats_ = EpisodeStats{};
  if (source_) {
    runner_.reset_controller();
    begin_cycle();
  }
}

double Episode::task_error() const { return task_.error(sim_.object_state(), goal_); }

}  // namespace fg
