#include "engine/gait_controller.h"

#include "engine/json_reader.h"

namespace fg {

namespace {

// A phase has timed out when its time is within this of the limit (s): the time in a phase is a
// sum of steps, whose rounding would otherwise let a phase of exactly N steps run one more.
constexpr double kPhaseTimeSlack = 1e-9;

}  // namespace

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::kApproach:
      return "approach";
    case Phase::kActuate:
      return "actuate";
    case Phase::kRelease:
      return "release";
  }
  return "?";
}

const char* reason_name(TransitionReason r) {
  switch (r) {
    case TransitionReason::kNone:
      return "none";
    case TransitionReason::kQualityReached:
      return "quality reached";
    case TransitionReason::kQualityLost:
      return "quality lost";
    case TransitionReason::kSmallJointSpeed:
      return "small joint speed";
    case TransitionReason::kTimeout:
      return "time-out";
    case TransitionReason::kGoalReached:
      return "goal reached";
    case TransitionReason::kGoalMoved:
      return "goal moved";
  }
  return "?";
}

ControllerParams load_controller_params(const TaskConfig& task) {
  const JsonReader root(task.document, task.source_file);
  const JsonReader c = root.at("controller");
  ControllerParams p;
  p.quality_target = task.quality_target;
  p.quality_floor = c.at("quality_floor").number_in(0, p.quality_target);
  p.joint_speed_threshold = c.at("joint_speed_threshold").number_in(1e-3, 100);
  p.max_phase_time = c.at("max_phase_time").number_in(0.017, 10);
  p.min_phase_time = c.at("min_phase_time").number_in(0, p.max_phase_time);
  // Optional: the knob's shipped file predates it and its policy is hashed with the file.
  if (c.raw().contains("resume_ratio")) p.resume_ratio = c.at("resume_ratio").number_in(1, 100);
  if (c.raw().contains("hold_in_place")) p.hold_in_place = c.at("hold_in_place").boolean();
  return p;
}

namespace {

void enter(ControllerState& s, Phase next, TransitionReason why, ControllerEvent& e) {
  if (s.phase == Phase::kRelease && next == Phase::kApproach) {
    ++s.cycles;
    e.cycle_completed = true;
  }
  s.phase = next;
  s.time_in_phase = 0;
  s.last_reason = why;
  e.transitioned = true;
}

Phase next_phase(Phase p) { return static_cast<Phase>((static_cast<int>(p) + 1) % 3); }

}  // namespace

ControllerEvent update_controller(const ControllerParams& params, const ControllerInputs& in,
                                  ControllerState& s) {
  ControllerEvent e;
  s.time_in_phase += in.dt;

  // At the goal the hand holds in release (paper §3.1 allows actuate or release): holding in
  // actuate keeps pushing and drags the object off the goal. It resumes with a new approach
  // when the goal moves away (beyond resume_ratio, so noise at the boundary does not toggle it).
  if (s.holding) {
    if (in.goal_ratio > params.resume_ratio) {
      s.holding = false;
      enter(s, Phase::kApproach, TransitionReason::kGoalMoved, e);
    }
    return e;
  }
  if (s.phase != Phase::kApproach && in.goal_ratio <= 1) {
    s.holding = true;
    if (s.phase == Phase::kActuate) {
      enter(s, Phase::kRelease, TransitionReason::kGoalReached, e);
    } else {
      s.last_reason = TransitionReason::kGoalReached;
      e.transitioned = true;
    }
    return e;
  }

  if (s.phase == Phase::kApproach && in.grasp_quality >= params.quality_target) {
    enter(s, Phase::kActuate, TransitionReason::kQualityReached, e);
  } else if (s.phase == Phase::kActuate && in.grasp_quality < params.quality_floor) {
    enter(s, Phase::kRelease, TransitionReason::kQualityLost, e);
  } else if (s.time_in_phase >= params.max_phase_time - kPhaseTimeSlack) {
    enter(s, next_phase(s.phase), TransitionReason::kTimeout, e);
  } else if (s.time_in_phase >= params.min_phase_time &&
             in.joint_speed < params.joint_speed_threshold) {
    enter(s, next_phase(s.phase), TransitionReason::kSmallJointSpeed, e);
  }
  return e;
}

}  // namespace fg
