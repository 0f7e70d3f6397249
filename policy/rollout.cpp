#include "policy/rollout.h"

#include <algorithm>
#include <cmath>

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
  const ObjectiveParams& w = settings.objective;
  const ControllerParams& cp = settings.controller;
  const double dt = sim.dt();
  const double qbar = cp.quality_target;
  const JointVector stiffness = sim.hand().stiffness();
  const double length = task.config().characteristic_length;

  sim.restore(start);
  RolloutResult r;
  r.object_before = sim.object_state();
  r.error_before = task.error(r.object_before, goal);

  ControllerState state;
  sim.set_targets(poses.pose[0]);
  double quality_shortfall = 0;
  int actuation_steps = 0;
  double participation = 0, release_wrench = 0, effort = 0, back = 0;
  // A cycle has at most three phases of max_phase_time each.
  const int max_steps = static_cast<int>(std::ceil(3 * cp.max_phase_time / dt)) + 3;
  bool actuation_done = false;
  double phase_start = sim.time();

  for (int i = 0; i < max_steps; ++i) {
    if (sim.step() == StepStatus::kResetAfterNaN) {
      r.dropped = true;  // a blown-up rollout is scored like a drop: it must never win
      break;
    }
    ++r.steps;
    const Phase phase = state.phase;
    const double q = sim.grasp_quality();
    const ObjectState object = sim.object_state();
    const double error = task.error(object, goal);
    const JointVector angles = sim.joint_angles();

    // Lg (§4.5): effort toward the current target and contacts on the back of fingers.
    effort += (stiffness.cwiseProduct(sim.targets() - angles)).norm() * dt;
    std::array<bool, kNumFingers> back_finger{};
    for (const Contact& c : sim.contacts()) {
      if (c.on_back && c.finger >= 0) back_finger[c.finger] = true;
    }
    for (bool b : back_finger) back += b ? dt : 0;

    if (phase == Phase::kActuate) {
      // LQ and LP (§4.3).
      quality_shortfall += std::max(0.0, qbar - q);
      ++actuation_steps;
      const auto forces = sim.finger_forces();
      for (int f = 0; f < kNumFingers; ++f) {
        if (w.participating[f] && forces[f] < w.force_epsilon)
          participation += (w.force_epsilon - forces[f]) * dt;
        if (!w.participating[f] && forces[f] > w.force_epsilon)
          participation += (forces[f] - w.force_epsilon) * dt;
      }
    } else if (phase == Phase::kRelease) {
      // Lw (§4.4): net contact wrench on the object, torque over the characteristic length.
      const Eigen::Vector3d center = sim.object_pose().translation();
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
      for (const Contact& c : sim.contacts()) {
        force += c.force;
        torque += (c.position - center).cross(c.force) / length;
      }
      release_wrench += std::sqrt(force.squaredNorm() + torque.squaredNorm()) * dt;
    }

    if (task.dropped(object)) {
      r.dropped = true;
      break;
    }
    ControllerInputs in{q, sim.joint_velocities().norm(), task.goal_ratio(object, goal), dt};
    const ControllerEvent e = update_controller(cp, in, state);
    if (state.holding) {
      // The controller holds in release (it leaves actuate for release on reaching the goal).
      sim.set_targets(poses.pose[static_cast<int>(state.phase)]);
      r.dropped = !stays_in_hand(sim, task, settings.hold_check_seconds, r.steps);
      r.holding = !r.dropped && task.goal_ratio(sim.object_state(), goal) <= 1;
      break;
    }
    if (e.transitioned) {
      r.phase_time[static_cast<int>(phase)] = sim.time() - phase_start;
      phase_start = sim.time();
      r.phase_end[static_cast<int>(phase)] = state.last_reason;
      if (phase == Phase::kApproach) {
        // L0 (§4.2): quality when the approach ends.
        r.reached_quality = state.last_reason == TransitionReason::kQualityReached;
        r.terms.approach = w.approach * std::max(0.0, qbar - q);
      }
      if (phase == Phase::kActuate) {
        r.error_after_actuation = error;
        r.object_after_actuation = object;
        actuation_done = true;
      }
      if (e.cycle_completed) break;
      sim.set_targets(poses.pose[static_cast<int>(state.phase)]);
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
  if (r.steps > 0 && state.phase == Phase::kApproach && !r.reached_quality &&
      r.terms.approach == 0) {
    r.terms.approach = w.approach * std::max(0.0, qbar - sim.grasp_quality());
  }
  r.terms.task = w.task * r.error_after_actuation;
  r.terms.quality =
      actuation_steps > 0 ? w.quality * quality_shortfall / actuation_steps : w.quality * qbar;
  r.terms.participation = w.participation * participation;
  r.terms.release_wrench = w.release_wrench * release_wrench;
  r.terms.effort = w.effort * effort;
  r.terms.back_contact = w.back_contact * back;
  if (r.dropped) r.terms.drop = w.drop;
  if (settings.value && !r.dropped) r.terms.value = -w.value * settings.value(sim, goal);
  r.objective = r.terms.total();
  return r;
}

}  // namespace fg
