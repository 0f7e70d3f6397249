#pragma once
// `fingergait view --demo`: the hand works through random goals unattended. A goal counts as
// reached after the task's eval hold time inside its success tolerance (as in `fingergait eval
// --sequential`); a goal not reached within the task's eval time limit is given up; a dropped
// object is shown for a moment, then the episode restarts. Each of these draws the next goal.
// No GL: the tests run it on a headless Session.

#include <optional>

#include "app/viewer/session/session.h"
#include "policy/measuring/evaluation.h"

namespace fg::viewer {

/// Why the demo moved on to a new goal.
enum class DemoEvent { kNone, kReached, kTimedOut, kDropped };

/// Name of an event for the panel ("reached", "timed out", "dropped", "-").
const char* demo_event_name(DemoEvent e);

/// Draws a new goal whenever the current one is reached, times out or the object drops.
class DemoDriver {
 public:
  /// Simulated seconds a dropped object stays on view before the episode restarts.
  static constexpr double kDropShowSeconds = 1.0;

  /// Success thresholds, hold time and time limit from the session's task ("eval" section).
  explicit DemoDriver(const Session& session);
  /// Given thresholds, hold time and time limit.
  explicit DemoDriver(const EvalParams& params) : params_(params) {}

  /// Starts on `first`, or on a random goal when none is given (the task's default goal is
  /// often where the object already is, so nothing would move), and resets the episode so its
  /// first cycle aims at it; counters back to zero.
  void start(Session& session, const std::optional<Goal>& first = std::nullopt);
  /// Call after each Session::step(): counts the time on this goal and moves on when it is
  /// reached, timed out or dropped. A goal set by the user, or a reset, restarts the clock.
  DemoEvent after_step(Session& session);

  /// Goals reached (held for hold_seconds) so far.
  int reached() const { return reached_; }
  /// Goals given up after the time limit.
  int timed_out() const { return timed_out_; }
  /// Episodes restarted after a drop.
  int drops() const { return drops_; }
  /// Goals started so far, the current one included.
  int goals() const { return goals_; }
  /// Simulated seconds on the current goal.
  double seconds_on_goal() const { return steps_on_goal_ * dt_; }
  /// Simulated seconds the object has been inside the tolerance without a break (0 outside).
  double seconds_held() const {
    return inside_since_ < 0 ? 0 : (steps_on_goal_ - inside_since_) * dt_;
  }
  /// Why the previous goal ended.
  DemoEvent last_event() const { return last_event_; }
  /// Where the previous goal ended: its rotation (rad; an angle goal's angle) and position (m)
  /// errors when the demo moved on, or -1 before the first goal ended.
  double last_rotation_error() const { return last_rotation_error_; }
  double last_position_error() const { return last_position_error_; }
  /// Thresholds, hold time and time limit in use.
  const EvalParams& params() const { return params_; }

 private:
  void next_goal(Session& session, DemoEvent why);
  void restart_clock(const Session& session);

  EvalParams params_;
  double dt_ = 0;
  // The goal the demo (or the user) last set, to notice goals set elsewhere.
  Goal goal_;
  double last_time_ = 0;
  int steps_on_goal_ = 0;
  // steps_on_goal_ when the object last entered the tolerance, or -1 while outside.
  int inside_since_ = -1;
  int reached_ = 0;
  int timed_out_ = 0;
  int drops_ = 0;
  int goals_ = 0;
  DemoEvent last_event_ = DemoEvent::kNone;
  double last_rotation_error_ = -1;
  double last_position_error_ = -1;
};

}  // namespace fg::viewer
