#pragma once
// Viewer settings remembered between runs (window size, camera, toggles, speed, last task) in
// a small JSON file: $XDG_CONFIG_HOME/fingergait/viewer.json, else ~/.config/fingergait/.
// A missing file means defaults; a corrupt one is reported in one line and defaults are used.

#include <iosfwd>
#include <string>

#include "app/viewer/interaction/camera.h"
#include "engine/assets.h"

namespace fg::viewer {

/// What the 3D view shows besides the hand and the object.
struct ViewToggles {
  bool contacts = true;
  bool forces = true;
  bool transparent_hand = false;
  bool shadows = true;
  bool goal_gizmo = true;
  bool help = false;
  /// Arrow length per newton of contact force (m/N).
  double force_scale = 0.004;
};

/// Everything the viewer remembers.
struct ViewerSettings {
  int window_width = 1280;
  int window_height = 720;
  /// False until a camera was saved; the viewer then frames the task itself.
  bool has_camera = false;
  OrbitCamera camera;
  ViewToggles toggles;
  double speed = 1.0;
  std::string last_task = default_task_name();
};

/// $XDG_CONFIG_HOME/fingergait/viewer.json, else $HOME/.config/fingergait/viewer.json ("" if
/// neither is set).
std::string settings_path();

/// Reads `path`; on a parse or type error writes one line to `warn` and uses defaults for
/// what could not be read. A missing file gives defaults silently.
ViewerSettings load_settings(const std::string& path, std::ostream& warn);

/// Writes `path` (creating its folder) via a temporary file; false and one line to `warn` on
/// failure.
bool save_settings(const ViewerSettings& s, const std::string& path, std::ostream& warn);

}  // namespace fg::viewer
