#pragma once
// The GLFW window with its OpenGL 3.3 core context and Dear ImGui's GLFW/OpenGL3 backends,
// created and torn down in the right order. Only ever opened after a display was found.

#include <string>

struct GLFWwindow;

namespace fg::viewer {

/// How to open the window.
struct WindowOptions {
  int width = 1280;
  int height = 720;
  std::string title = "fingergait";
  bool resizable = true;
  /// Keep 4x MSAA even on a software renderer (screenshots, videos: looks over frame rate).
  bool msaa_on_software = false;
  bool vsync = true;
};

/// GLFW + GL context + ImGui backends.
class Window {
 public:
  Window() = default;
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// Initialises GLFW and opens the window; false and a one-line reason in `error` on failure.
  bool open(const WindowOptions& o, std::string* error);
  /// Starts Dear ImGui on the window; call after installing the app's own GLFW callbacks,
  /// which ImGui's backend then chains to.
  void start_imgui();

  /// The GLFW window (null until opened).
  GLFWwindow* handle() const { return window_; }
  /// True once start_imgui() ran.
  bool imgui_started() const { return imgui_; }
  /// The GL renderer string ("llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& renderer() const { return renderer_; }
  /// Window size in screen coordinates (what cursor positions use).
  void size(int* w, int* h) const;
  /// Framebuffer size in pixels (what GL uses).
  void framebuffer_size(int* w, int* h) const;

 private:
  GLFWwindow* window_ = nullptr;
  bool glfw_ = false;
  bool imgui_ = false;
  std::string renderer_;
};

}  // namespace fg::viewer
