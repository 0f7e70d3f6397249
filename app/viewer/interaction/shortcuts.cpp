#include "app/viewer/interaction/shortcuts.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key codes only (macros): this file links no GLFW

namespace fg::viewer {

Action key_action(int key, int mods, bool repeat) {
  const bool ctrl = mods & GLFW_MOD_CONTROL;
  // Holding a key repeats only what makes sense to repeat.
  switch (key) {
    case GLFW_KEY_RIGHT:
      return Action::kStep;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      return Action::kSlower;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      return Action::kFaster;
    default:
      break;
  }
  if (repeat) return Action::kNone;
  if (ctrl) {
    if (key == GLFW_KEY_P) return Action::kScreenshot;
    if (key == GLFW_KEY_Q) return Action::kQuit;
    return Action::kNone;
  }
  switch (key) {
    case GLFW_KEY_SPACE:
      return Action::kTogglePause;
    case GLFW_KEY_BACKSPACE:
      return Action::kReset;
    case GLFW_KEY_R:
      return Action::kRandomGoal;
    case GLFW_KEY_C:
      return Action::kToggleContacts;
    case GLFW_KEY_F:
      return Action::kToggleForces;
    case GLFW_KEY_T:
      return Action::kToggleTransparent;
    case GLFW_KEY_S:
      return Action::kToggleShadows;
    case GLFW_KEY_G:
      return Action::kToggleGizmo;
    case GLFW_KEY_TAB:
      return Action::kTogglePanel;
    case GLFW_KEY_F1:
      return Action::kToggleHelp;
    case GLFW_KEY_ESCAPE:
      return Action::kCloseHelp;
    default:
      return Action::kNone;
  }
}

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> list = {
      {"Space", "pause / run"},
      {"Right arrow", "single step (pauses)"},
      {"Backspace", "reset the episode"},
      {"- / =", "slower / faster (1/16x .. 4x)"},
      {"R", "random goal"},
      {"C", "contact points"},
      {"F", "contact force arrows"},
      {"T", "transparent hand"},
      {"S", "shadows"},
      {"G", "goal gizmo"},
      {"Tab", "hide / show the panel"},
      {"Ctrl+P", "screenshot (PNG in the current folder)"},
      {"F1 / Esc", "this help / close it"},
      {"Ctrl+Q", "quit"},
      {"Left drag", "orbit; on a goal handle: drag the goal"},
      {"Right drag", "pan"},
      {"Ctrl+right-drag", "pull the object with a spring"},
      {"Scroll", "zoom"},
      {"Double-click", "centre the view on the point"},
  };
  return list;
}

}  // namespace fg::viewer
