#pragma once
// Fixed-step physics decoupled from the frame rate: wall time (scaled by the chosen speed)
// fills an accumulator that is drained in whole physics steps, with a cap on steps per frame
// so a slow frame cannot snowball. Also measures the real-time factor actually achieved.

#include <cstdint>

namespace fg::viewer {

/// Decides how many physics steps each frame runs.
class SimClock {
 public:
  /// Speed levels the -/= keys step through (1 = real time).
  static constexpr double kSpeeds[] = {1.0 / 16, 1.0 / 8, 1.0 / 4, 1.0 / 2, 1.0, 2.0, 4.0};
  static constexpr int kNumSpeeds = 7;

  /// Steps of `dt` seconds, at most `max_steps_per_frame` per frame.
  explicit SimClock(double dt, int max_steps_per_frame = 8);

  /// Takes the wall time since the last frame and returns the steps to run now.
  int advance(double wall_seconds);

  /// Pausing drops the accumulated time, so resuming does not jump.
  void set_paused(bool paused);
  /// Flips between paused and running.
  void toggle_pause() { set_paused(!paused_); }
  /// True while paused.
  bool paused() const { return paused_; }
  /// Pauses and makes the next advance() return exactly one step.
  void request_single_step();
  /// Lockstep: one step per frame whatever the wall time (deterministic screenshots, videos).
  void set_lockstep(bool on) { lockstep_ = on; }
  /// True in lockstep.
  bool lockstep() const { return lockstep_; }

  /// One speed level slower / faster.
  void slower();
  void faster();
  /// Picks the speed level nearest to `speed`.
  void set_speed(double speed);
  /// Chosen speed (simulated seconds per wall second).
  double speed() const { return kSpeeds[speed_index_]; }

  /// Simulated seconds per wall second over the last ~0.5 s (0 while paused).
  double real_time_factor() const { return rtf_; }
  /// Steps skipped because a frame hit the cap (the simulation fell behind real time).
  int64_t dropped_steps() const { return dropped_; }

 private:
  double dt_;
  int max_steps_;
  int speed_index_ = 4;
  bool paused_ = false;
  bool single_step_ = false;
  bool lockstep_ = false;
  double accumulator_ = 0;
  int64_t dropped_ = 0;
  // Real-time factor window.
  double window_wall_ = 0;
  double window_sim_ = 0;
  double rtf_ = 0;
};

}  // namespace fg::viewer
