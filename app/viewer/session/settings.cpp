#include "app/viewer/session/settings.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>

#include <nlohmann/json.hpp>

namespace fg::viewer {

namespace {

using nlohmann::json;

// Reads j[key] into out when present; a value of the wrong type is noted in `bad` and skipped.
template <class T>
void read(const json& j, const char* key, T& out, std::string& bad) {
  if (!j.is_object() || !j.contains(key)) return;
  try {
    out = j.at(key).get<T>();
  } catch (const json::exception&) {
    if (bad.empty()) bad = key;
  }
}

}  // namespace

std::string settings_path() {
  namespace fs = std::filesystem;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) {
    return (fs::path(xdg) / "fingergait" / "viewer.json").string();
  }
  if (const char* home = std::getenv("HOME"); home && *home) {
    return (fs::path(home) / ".config" / "fingergait" / "viewer.json").string();
  }
  return "";
}

ViewerSettings load_settings(const std::string& path, std::ostream& warn) {
  ViewerSettings s;
  if (path.empty()) return s;
  std::ifstream in(path);
  if (!in) return s;
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    warn << "fingergait: ignoring corrupt settings file " << path << " (" << e.what()
         << "); using defaults\n";
    return s;
  }
  if (!j.is_object()) {
    warn << "fingergait: ignoring settings file " << path
         << " (expected a JSON object); using defaults\n";
    return s;
  }
  std::string bad;
  const json empty = json::object();
  const json& win = j.contains("window") ? j["window"] : empty;
  read(win, "width", s.window_width, bad);
  read(win, "height", s.window_height, bad);
  if (j.contains("camera")) {
    const json& c = j["camera"];
    OrbitCamera cam;
    std::array<double, 3> target{cam.target.x(), cam.target.y(), cam.target.z()};
    const std::string before = bad;
    read(c, "target", target, bad);
    read(c, "yaw", cam.yaw, bad);
    read(c, "pitch", cam.pitch, bad);
    read(c, "distance", cam.distance, bad);
    cam.target = Eigen::Vector3d(target[0], target[1], target[2]);
    if (bad == before && cam.target.allFinite() && cam.distance > 0) {
      s.camera = cam;
      s.camera.zoom(0);  // clamps the distance into range
      s.has_camera = true;
    }
  }
  const json& v = j.contains("view") ? j["view"] : empty;
  read(v, "contacts", s.toggles.contacts, bad);
  read(v, "forces", s.toggles.forces, bad);
  read(v, "transparent_hand", s.toggles.transparent_hand, bad);
  read(v, "shadows", s.toggles.shadows, bad);
  read(v, "goal_gizmo", s.toggles.goal_gizmo, bad);
  read(v, "help", s.toggles.help, bad);
  read(v, "force_scale", s.toggles.force_scale, bad);
  read(j, "speed", s.speed, bad);
  read(j, "task", s.last_task, bad);
  // Sizes outside what a screen can show are as bad as wrong types.
  if (s.window_width < 200 || s.window_width > 16384 || s.window_height < 150 ||
      s.window_height > 16384) {
    if (bad.empty()) bad = "window";
    s.window_width = ViewerSettings{}.window_width;
    s.window_height = ViewerSettings{}.window_height;
  }
  if (!bad.empty()) {
    warn << "fingergait: settings file " << path << ": bad value for \"" << bad
         << "\"; using defaults for it\n";
  }
  return s;
}

bool save_settings(const ViewerSettings& s, const std::string& path, std::ostream& warn) {
  namespace fs = std::filesystem;
  if (path.empty()) return false;
  const json j = {
      {"format", "fingergait-viewer/1"},
      {"window", {{"width", s.window_width}, {"height", s.window_height}}},
      {"camera",
       {{"target", {s.camera.target.x(), s.camera.target.y(), s.camera.target.z()}},
        {"yaw", s.camera.yaw},
        {"pitch", s.camera.pitch},
        {"distance", s.camera.distance}}},
      {"view",
       {{"contacts", s.toggles.contacts},
        {"forces", s.toggles.forces},
        {"transparent_hand", s.toggles.transparent_hand},
        {"shadows", s.toggles.shadows},
        {"goal_gizmo", s.toggles.goal_gizmo},
        {"help", s.toggles.help},
        {"force_scale", s.toggles.force_scale}}},
      {"speed", s.speed},
      {"task", s.last_task},
  };
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  // Write a temporary file and rename it, so a crash mid-write cannot leave a corrupt file.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    if (!out) {
      warn << "fingergait: could not write settings file " << tmp << "\n";
      return false;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    warn << "fingergait: could not write settings file " << path << ": " << ec.message() << "\n";
    return false;
  }
  return true;
}

}  // namespace fg::viewer
