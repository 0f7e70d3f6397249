#include "app/viewer/gl/resource_paths.h"

#include <cstdlib>
#include <filesystem>

#ifndef FINGERGAIT_SOURCE_SHADERS
#define FINGERGAIT_SOURCE_SHADERS "shaders"
#endif

namespace fg::viewer {

std::string default_shaders_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("FINGERGAIT_SHADERS"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path()) {
      if (fs::is_regular_file(p / "shaders" / "mesh.vert")) return (p / "shaders").string();
      if (fs::is_regular_file(p / "share" / "fingergait" / "shaders" / "mesh.vert")) {
        return (p / "share" / "fingergait" / "shaders").string();
      }
    }
  }
  return FINGERGAIT_SOURCE_SHADERS;
}

std::string panel_font_file() {
  // DejaVu Sans ships with Debian's fontconfig set-up; it reads better than the built-in font.
  for (const char* f : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                        "/usr/share/fonts/dejavu/DejaVuSans.ttf"}) {
    if (std::filesystem::is_regular_file(f)) return f;
  }
  return "";
}

}  // namespace fg::viewer
