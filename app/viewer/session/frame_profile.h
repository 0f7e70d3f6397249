#pragma once
// Where each frame's time goes (physics, scene, ImGui, capture, swap), for the panel and for
// `fingergait view --profile`, which prints the averages, the worst frame and the real-time
// factor on exit.

#include <iosfwd>

namespace fg::viewer {

/// Milliseconds spent in each part of one frame.
struct FrameTimes {
  double events = 0;
  double physics = 0;
  double scene_build = 0;
  double scene_render = 0;
  double ui_build = 0;
  double ui_render = 0;
  double capture = 0;
  double swap = 0;
  double total = 0;
  int steps = 0;
};

/// Simulated and wall seconds over a whole render loop.
struct RunTotals {
  double sim_seconds = 0;
  double wall_seconds = 0;
};

/// Simulated seconds per wall second (0 when no wall time passed).
double real_time_factor(const RunTotals& run);

/// Running sums, the worst frame and an exponentially smoothed view for display.
class FrameProfile {
 public:
  /// Adds one frame.
  void add(const FrameTimes& t);
  /// Smoothed recent frame (what the panel shows).
  const FrameTimes& recent() const { return recent_; }
  /// Average over all frames added, skipping the first `kWarmupFrames`.
  FrameTimes average() const;
  /// Frames added so far.
  int frames() const { return frames_; }
  /// The longest frame after the warm-up (all zero before one is counted).
  const FrameTimes& worst() const { return worst_; }
  /// Index (from 0, warm-up included) of the worst frame, or -1.
  int worst_frame() const { return worst_frame_; }
  /// Prints the averages as a small table, then the worst frame and the line
  /// "real-time factor X" for `run`.
  void print(std::ostream& out, int width, int height, const RunTotals& run) const;

  /// Frames ignored by average() (shader compilation, first uploads, ImGui's first layout).
  static constexpr int kWarmupFrames = 10;

 private:
  FrameTimes sum_;
  FrameTimes recent_;
  FrameTimes worst_;
  int worst_frame_ = -1;
  int frames_ = 0;
  int counted_ = 0;
};

}  // namespace fg::viewer
