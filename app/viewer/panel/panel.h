#pragma once
// The live panel (Dear ImGui 1.86) docked to the right edge: simulation controls, task and
// policy choosers, the goal, the phase, grasp quality over time, contact forces, view toggles,
// and the F1 help. The panel only reports what the user asked for; the app acts on it.

#include <string>
#include <vector>

#include "app/viewer/session/demo_driver.h"
#include "app/viewer/session/frame_profile.h"
#include "app/viewer/session/session.h"
#include "app/viewer/session/settings.h"
#include "app/viewer/session/sim_clock.h"

namespace fg::viewer {

/// What the user asked for this frame through the panel.
struct PanelRequests {
  bool toggle_pause = false;
  bool single_step = false;
  bool reset = false;
  bool slower = false;
  bool faster = false;
  bool screenshot = false;
  bool random_goal = false;
  /// Name of the task to switch to, or "".
  std::string switch_task;
  /// Drive the hand with `policy_file` (a name from Session::policy_files(), "" for the
  /// fixed cycle).
  bool choose_policy = false;
  std::string policy_file;
  /// Turn the policy's online refinement on or off.
  bool toggle_refine = false;
};

/// Read-only facts the panel shows besides the session.
struct PanelStatus {
  const SimClock* clock = nullptr;
  const FrameTimes* times = nullptr;
  /// The demo's goal counts and clock, or nullptr without --demo.
  const DemoDriver* demo = nullptr;
};

/// The panel and the help window.
class Panel {
 public:
  /// Width of the panel in window pixels; the 3D view uses the rest.
  static constexpr float kWidth = 380.0f;

  /// Draws the panel at the right edge of a window of the given size and returns the requests.
  PanelRequests draw(Session& session, ViewToggles& toggles, const PanelStatus& status,
                     float window_width, float window_height);
  /// Forgets typed-in fields and messages (after a task switch).
  void forget_session();
  /// Draws the help window over the 3D view while toggles.help is set.
  void draw_help(ViewToggles& toggles, float view_width, float window_height);

 private:
  // Draws the policy combo and what runs (or why a policy was refused).
  void policy_chooser(Session& session, PanelRequests& req);
  // Draws the goal fields; true when "Random goal" was pressed.
  bool goal_section(Session& session);
  std::string goal_message_;
  bool goal_error_ = false;
  // Goal fields being typed in (kept while the field has focus).
  double angle_deg_ = 0;
  float pose_rotation_deg_[3] = {0, 0, 0};
  float pose_offset_mm_[3] = {0, 0, 0};
  bool editing_ = false;
  bool policy_combo_open_ = false;
};

}  // namespace fg::viewer
