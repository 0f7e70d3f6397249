#pragma once
// Turns the scene's draw items into pixels: sky, floor, planar shadows, opaque items, then
// translucent ones back to front, then an "x-ray" pass that shows hidden contacts, forces
// and gizmo parts faintly. Needs a current OpenGL 3.3 core context.

#include <array>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "app/viewer/gl/mesh.h"
#include "app/viewer/gl/shader.h"
#include "app/viewer/interaction/camera.h"
#include "app/viewer/session/scene.h"

namespace fg::viewer {

/// A rectangle of the framebuffer in pixels, GL convention (origin bottom-left).
struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;
};

/// Draws scenes.
class Renderer {
 public:
  /// Sky gradient colours (the panel test relies on the 3D background being light).
  static constexpr float kSkyTop[3] = {0.50f, 0.60f, 0.74f};
  static constexpr float kSkyBottom[3] = {0.86f, 0.89f, 0.93f};

  /// Compiles the shaders in `shader_dir` and uploads the unit meshes; throws
  /// std::runtime_error naming the shader file on failure.
  explicit Renderer(const std::string& shader_dir);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws the items as seen by the camera into the viewport.
  void render(const std::vector<DrawItem>& items, const OrbitCamera& camera, const Viewport& vp,
              bool shadows);

 private:
  // Shader variants of mesh.frag (see its header comment).
  enum Variant { kLitPlain, kLitBall, kLitDial, kFloor, kGhost, kGlow, kFlat, kNumVariants };

  static Variant lit_variant(const DrawItem& item);
  const GpuMesh& mesh_for(const DrawItem& item);
  void draw_item(const DrawItem& item, Variant v,
                 const Eigen::Matrix4f& extra = Eigen::Matrix4f::Identity());
  void set_alpha_scale(float a);

  std::array<std::unique_ptr<ShaderProgram>, kNumVariants> programs_;
  const ShaderProgram* current_ = nullptr;
  ShaderProgram sky_program_;
  // Small spheres (contacts, nails, markers) get a coarse mesh: software GL is vertex-bound.
  GpuMesh sphere_, small_sphere_, cylinder_, cone_, floor_;
  // Meshes that depend on sizes (capsules, tori, rounded boxes), built once per size.
  std::map<std::tuple<int, float, float, float, float>, GpuMesh> sized_;
  unsigned empty_vao_ = 0;
};

}  // namespace fg::viewer
