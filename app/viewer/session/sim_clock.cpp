#include "app/viewer/session/sim_clock.h"

#include <algorithm>
#include <cmath>

namespace fg::viewer {

namespace {
// A frame longer than this (window dragged, debugger) counts as this long.
constexpr double kMaxFrameSeconds = 0.25;
constexpr double kRtfWindowSeconds = 0.5;
}  // namespace

SimClock::SimClock(double dt, int max_steps_per_frame) : dt_(dt), max_steps_(max_steps_per_frame) {}

int SimClock::advance(double wall_seconds) {
  wall_seconds = std::clamp(wall_seconds, 0.0, kMaxFrameSeconds);
  int steps = 0;
  if (paused_) {
    accumulator_ = 0;
    steps = single_step_ ? 1 : 0;
    single_step_ = false;
  } else if (lockstep_) {
    steps = 1;
  } else {
    accumulator_ += wall_seconds * speed();
    steps = static_cast<int>(std::floor(accumulator_ / dt_ + 1e-9));
    if (steps > max_steps_) {
      // Fell behind: run the cap and forget the rest instead of catching up later.
      dropped_ += steps - max_steps_;
      steps = max_steps_;
      accumulator_ = 0;
    } else {
      accumulator_ = std::max(0.0, accumulator_ - steps * dt_);
    }
  }
  window_wall_ += wall_seconds;
  window_sim_ += steps * dt_;
  if (window_wall_ >= kRtfWindowSeconds) {
    rtf_ = paused_ ? 0 : window_sim_ / window_wall_;
    window_wall_ = 0;
    window_sim_ = 0;
  }
  return steps;
}

void SimClock::set_paused(bool paused) {
  paused_ = paused;
  accumulator_ = 0;
  if (paused) rtf_ = 0;
}

void SimClock::request_single_step() {
  set_paused(true);
  single_step_ = true;
}

void SimClock::slower() { speed_index_ = std::max(0, speed_index_ - 1); }

void SimClock::faster() { speed_index_ = std::min(kNumSpeeds - 1, speed_index_ + 1); }

void SimClock::set_speed(double speed) {
  int best = 0;
  for (int i = 1; i < kNumSpeeds; ++i) {
    if (std::abs(std::log(kSpeeds[i] / speed)) < std::abs(std::log(kSpeeds[best] / speed)))
      best = i;
  }
  speed_index_ = speed > 0 && std::isfinite(speed) ? best : 4;
}

}  // namespace fg::viewer
