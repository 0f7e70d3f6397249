#pragma once
// The interactive viewer: a GLFW window with an OpenGL 3.3 core context, the physics loop at a
// fixed step decoupled from the frame rate, mouse and keyboard input, the ImGui panel, and the
// demo outputs (deterministic screenshots, videos at the simulation rate, --profile).

#include <string>

#include "engine/goal_text.h"

namespace fg::viewer {

/// Options of `fingergait view`.
struct ViewOptions {
  /// Task name; "" means the last task from the settings (else knob).
  std::string task;
  std::string assets;
  /// Drive the hand with `policy` (a file; "" the task's shipped one), refusing to start when
  /// it does not load. Without it the shipped policy runs when it loads, else the fixed cycle.
  bool use_policy = false;
  std::string policy;
  /// Write a PNG after `frames` frames of one physics step each, then exit.
  std::string screenshot;
  /// Frames to run before exiting (0: until the window closes). Default 60 with --screenshot.
  /// Without --screenshot or --record the physics keeps to real time meanwhile.
  int frames = 0;
  /// Pipe every frame (one physics step each) to ffmpeg into this video file.
  std::string record;
  /// Window size (0: from the settings).
  int width = 0;
  int height = 0;
  /// Print where frame time goes, the worst frame and the real-time factor on exit (and run
  /// at speed x1 whatever speed is remembered).
  bool profile = false;
  /// The goal at the start (the task's default when none is given).
  GoalText goal;
  /// Draw a new random goal whenever the current one is reached, times out or drops.
  bool demo = false;
  /// Turn the ball policy's online refinement off at the start (the panel can turn it back on).
  bool no_refine = false;
};

/// True when DISPLAY or WAYLAND_DISPLAY is set (checked before GLFW is touched).
bool display_available();

/// Prints the one line saying there is no display and pointing at `fingergait run`; returns 2.
int report_no_display();

/// Runs the viewer; returns the process exit code. Assets, the --policy file and the goal are
/// loaded and checked first (their errors are thrown as AssetError or std::invalid_argument,
/// one line); then, without a display, this
/// reports it and returns 2 before GLFW is touched; a failing glfwInit or window creation
/// also returns 2 with a one-line message.
int run_viewer(const ViewOptions& options);

}  // namespace fg::viewer
