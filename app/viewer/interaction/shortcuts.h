#pragma once
// Keyboard shortcuts (docs/engine-notes.md §4): which key does what, and the list the F1 help
// shows. Pure mapping from GLFW key codes, so it is tested without a window.

#include <vector>

namespace fg::viewer {

/// What a key press asks the viewer to do.
enum class Action {
  kNone,
  kTogglePause,
  kStep,
  kReset,
  kSlower,
  kFaster,
  kRandomGoal,
  kToggleContacts,
  kToggleForces,
  kToggleTransparent,
  kToggleShadows,
  kToggleGizmo,
  kTogglePanel,
  kScreenshot,
  kToggleHelp,
  kCloseHelp,
  kQuit,
};

/// The action of a GLFW key press with modifier bits `mods`; held-key repeats only step and
/// change speed.
Action key_action(int key, int mods, bool repeat);

/// One line of the F1 help.
struct Shortcut {
  const char* keys;
  const char* action;
};

/// Every keyboard and mouse shortcut, in help order.
const std::vector<Shortcut>& shortcuts();

}  // namespace fg::viewer
