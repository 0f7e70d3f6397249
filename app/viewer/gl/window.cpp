#include "app/viewer/gl/window.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/viewer/gl/resource_paths.h"

namespace fg::viewer {

namespace {

std::string last_glfw_error = "unknown error";

void on_glfw_error(int, const char* description) {
  last_glfw_error = description ? description : "unknown error";
}

bool is_software(const std::string& renderer) {
  return renderer.find("llvmpipe") != std::string::npos ||
         renderer.find("softpipe") != std::string::npos;
}

}  // namespace

Window::~Window() {
  if (imgui_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (window_) glfwDestroyWindow(window_);
  if (glfw_) glfwTerminate();
}

bool Window::open(const WindowOptions& o, std::string* error) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    *error = "cannot open the display (" + last_glfw_error + ")";
    return false;
  }
  glfw_ = true;
  // 4x MSAA, except on a software renderer (llvmpipe) where it costs ~2.5x the frame time.
  for (int samples : {4, 0}) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, samples);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    glfwWindowHint(GLFW_RESIZABLE, o.resizable ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
    if (!window_) continue;
    glfwMakeContextCurrent(window_);
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    renderer_ = r ? r : "";
    if (samples == 0 || o.msaa_on_software || !is_software(renderer_)) break;
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
    window_ = nullptr;
  }
  if (!window_) {
    *error = "cannot create an OpenGL 3.3 core window (" + last_glfw_error + ")";
    return false;
  }
  glfwSwapInterval(o.vsync ? 1 : 0);
  return true;
}

void Window::start_imgui() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the panel has a fixed place; settings live in viewer.json
  if (const std::string font = panel_font_file(); !font.empty()) {
    io.Fonts->AddFontFromFileTTF(font.c_str(), 15.0f);
  }
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.WindowBorderSize = 0;
  style.FrameRounding = 3;
  style.GrabRounding = 3;
  style.ItemSpacing = ImVec2(7, 4);
  style.FramePadding = ImVec2(5, 2);
  style.WindowPadding = ImVec2(10, 8);
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.115f, 0.135f, 1.0f);
  style.Colors[ImGuiCol_Header] = ImVec4(0.20f, 0.28f, 0.40f, 1.0f);
  style.Colors[ImGuiCol_HeaderHovered] = ImVec4(0.26f, 0.36f, 0.52f, 1.0f);
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ = true;
}

void Window::size(int* w, int* h) const { glfwGetWindowSize(window_, w, h); }

void Window::framebuffer_size(int* w, int* h) const { glfwGetFramebufferSize(window_, w, h); }

}  // namespace fg::viewer
