#include "app/viewer/session/demo_driver.h"

namespace fg::viewer {

namespace {

bool same_goal(const Goal& a, const Goal& b) {
  return a.angle == b.angle && a.rotation.coeffs() == b.rotation.coeffs() && a.offset == b.offset;
}

}  // namespace

const char* demo_event_name(DemoEvent e) {
  switch (e) {
    case DemoEvent::kNone:
      return "-";
    case DemoEvent::kReached:
      return "reached";
    case DemoEvent::kTimedOut:
      return "timed out";
    case DemoEvent::kDropped:
      return "dropped";
  }
  return "-";
}

DemoDriver::DemoDriver(const Session& session) : params_(session.sections().eval) {}

void DemoDriver::start(Session& session, const std::optional<Goal>& first) {
  reached_ = timed_out_ = drops_ = goals_ = 0;
  last_event_ = DemoEvent::kNone;
  dt_ = session.episode().sim().dt();
  session.set_goal(first ? *first : session.random_goal());
  // The running cycle was chosen for the old goal; from the start state nothing visible changes.
  session.reset();
  goals_ = 1;
  restart_clock(session);
}

void DemoDriver::restart_clock(const Session& session) {
  goal_ = session.episode().goal();
  last_time_ = session.episode().sim().time();
  steps_on_goal_ = 0;
  inside_since_ = -1;
}

void DemoDriver::next_goal(Session& session, DemoEvent why) {
  last_event_ = why;
  const Episode& ep = session.episode();
  last_rotation_error_ = ep.task().rotation_error(ep.sim().object_state(), ep.goal());
  last_position_error_ = ep.task().position_error(ep.sim().object_state(), ep.goal());
  session.set_goal(session.random_goal());
  // After a drop the episode restarts; set first, so its first cycle aims at the new goal.
  if (why == DemoEvent::kDropped) session.reset();
  ++goals_;
  restart_clock(session);
}

DemoEvent DemoDriver::after_step(Session& session) {
  const Episode& ep = session.episode();
  const double now = ep.sim().time();
  // A goal typed, dragged or drawn by the user, or a reset, starts this goal's clock afresh.
  if (!same_goal(ep.goal(), goal_) || now < last_time_) restart_clock(session);
  last_time_ = now;
  ++steps_on_goal_;
  if (ep.stats().dropped) {
    inside_since_ = -1;
    if (now - ep.stats().drop_time < kDropShowSeconds - 1e-9) return DemoEvent::kNone;
    ++drops_;
    next_goal(session, DemoEvent::kDropped);
    return DemoEvent::kDropped;
  }
  if (within_tolerance(ep.task(), params_, ep.sim().object_state(), ep.goal())) {
    if (inside_since_ < 0) inside_since_ = steps_on_goal_;
    // Held from the step it entered, like evaluate_sequential.
    if (seconds_held() >= params_.hold_seconds - 1e-9) {
      ++reached_;
      next_goal(session, DemoEvent::kReached);
      return DemoEvent::kReached;
    }
  } else {
    inside_since_ = -1;
  }
  if (seconds_on_goal() >= params_.seconds - 1e-9) {
    ++timed_out_;
    next_goal(session, DemoEvent::kTimedOut);
    return DemoEvent::kTimedOut;
  }
  return DemoEvent::kNone;
}

}  // namespace fg::viewer
