#pragma once
// Where the viewer finds its files, wherever the binary is run from (like
// fg::default_assets_dir() for assets/).

#include <string>

namespace fg::viewer {

/// $FINGERGAIT_SHADERS, else shaders/ beside or above the running binary (or share/fingergait/
/// shaders there), else the source tree's shaders/.
std::string default_shaders_dir();

/// A TrueType font for the panel, or "" to use Dear ImGui's built-in one.
std::string panel_font_file();

}  // namespace fg::viewer
