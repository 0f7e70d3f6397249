#include "policy/core/rollout.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/cycle_runner.h"

namespace fg {

namespace {

// Steps `seconds` more with the hand's targets unchanged, counting the steps; false when the
// object leaves the hand (a blown-up state counts as leaving).
bool stays_in_hand(Simulation& sim, const Task& task, double seconds, int& steps) {
  const int n = static_cast<int>(std::lround(seconds / sim.dt()));
  for (int i = 0; i < n; ++i) {
    if (sim.step() == StepStatus::kResetAfterNaN) return false;
    ++steps;
    if (task.dropped(sim.object_state())) return false;
  }
  return true;
}

}  // namespace

RolloutResult run_cycle(Simulation& sim, const SimSnapshot& start, const Goal& goal,
                        const GaitPoses& poses, const RolloutSettings& settings) {
  const Task& task = sim.task();
  const ControllerParams& cp = settings.controller;
  const double dt = sim.dt();

  sim.restore(start);
  RolloutResult r;
  r.object_before = sim.object_state();
  r.error_before = task.error(r.object_before, goal);

  CycleRunner runner(sim, cp);
  runner.begin_cycle(poses);
  ObjectiveAccumulator objective(settings.objective, cp.quality_target, sim);
  // A cycle has at most three phases of max_phase_time each.
  const int max_steps = static_cast<int>(std::ceil(3 * cp.max_phase_time / dt)) + 3;
  bool actuation_done = false;
  double phase_start = sim.time();

  for (int i = 0; i < max_steps; ++i) {
    const CycleStep step = runner.advance();
    if (step.status == StepStatus::kResetAfterNaN) {
      r.dropped = true;  // a blown-up rollout is scored like a drop: it must never win
      break;
    }
    ++r.steps;
    objective.add_step(sim, step.phase, step.quality);
    if (task.dropped(step.object)) {
      r.dropped = true;
      break;
    }
    const ControllerEvent e = runner.update(step, goal);
    const ControllerState& state = runner.controller();
    if (state.holding) {
      r.dropped = !stays_in_hand(sim, task, settings.hold_check_seconds, r.steps);
      r.holding = !r.dropped && task.goal_ratio(sim.object_state(), goal) <= 1;
      break;
    }
    if (e.transitioned) {
      r.phase_time[static_cast<int>(step.phase)] = sim.time() - phase_start;
      phase_start = sim.time();
      r.phase_end[static_cast<int>(step.phase)] = state.last_reason;
      if (step.phase == Phase::kApproach) {
        r.reached_quality = state.last_reason == TransitionReason::kQualityReached;
        objective.score_approach(step.quality);
      }
      if (step.phase == Phase::kActuate) {
        r.error_after_actuation = task.error(step.object, goal);
        r.object_after_actuation = step.object;
        actuation_done = true;
      }
      if (e.cycle_completed) break;
    }
  }

  r.object_after = sim.object_state();
  r.error_after = task.error(r.object_after, goal);
  if (!r.dropped && !r.holding && task.can_drop()) {
    // A release can fling the ball, which leaves the hand only after the cycle ended: look
    // ahead with the hand still and count that as a drop, then rewind to the cycle's end.
    const SimSnapshot end = sim.save();
    int lookahead_steps = 0;
    r.dropped = !stays_in_hand(sim, task, settings.hold_check_seconds, lookahead_steps);
    sim.restore(end);
  }
  if (!actuation_done) {
    r.error_after_actuation = r.error_after;
    r.object_after_actuation = r.object_after;
  }
  if (r.steps > 0 && runner.controller().phase == Phase::kApproach && !r.reached_quality &&
      objective.approach() == 0) {
    objective.score_approach(sim.grasp_quality());
  }
  std::optional<double> end_value;
  if (settings.value && !r.dropped) end_value = settings.value(sim, goal);
  r.terms = objective.terms(r.error_after_actuation, r.dropped, end_value);
  r.objective = r.terms.total();
  return r;
}

}  // namespace fg
