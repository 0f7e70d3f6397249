#include "app/viewer/gl/renderer.h"

#include <algorithm>

#include <epoxy/gl.h>

namespace fg::viewer {

namespace {

// Direction towards the key light (also the shadows' light): high, a little to the side.
const Eigen::Vector3f kLightDir = Eigen::Vector3f(0.28f, -0.32f, 0.90f).normalized();
constexpr float kShadowHeight = 0.0008f;  // just above the floor, so the depth test passes
const Eigen::Vector4f kShadowColor(0.05f, 0.06f, 0.09f, 0.24f);
constexpr float kXrayAlpha = 0.3f;
// Spheres below this radius (m) use the coarse mesh.
constexpr float kSmallSphere = 0.01f;

// Projects geometry along the light onto the plane z = h (planar shadows).
Eigen::Matrix4f shadow_projection(const Eigen::Vector3f& l, float h) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 2) = -l.x() / l.z();
  m(1, 2) = -l.y() / l.z();
  m(2, 2) = 0;
  m(0, 3) = l.x() / l.z() * h;
  m(1, 3) = l.y() / l.z() * h;
  m(2, 3) = h;
  return m;
}

float specular_of(const DrawItem& d) {
  if (d.pattern == Pattern::kFloor) return 0.05f;
  if (d.pattern == Pattern::kDial || d.pattern == Pattern::kBall) return 0.45f;
  return 0.12f;  // skin
}

}  // namespace

Renderer::Renderer(const std::string& shader_dir)
    : sky_program_(shader_dir, "sky"),
      sphere_(sphere_mesh(28, 40)),
      small_sphere_(sphere_mesh(8, 12)),
      cylinder_(cylinder_mesh()),
      cone_(cone_mesh()),
      floor_(floor_mesh(3.0f)) {
  const char* defines[kNumVariants] = {
      "#define MODE 0\n#define PATTERN 0\n", "#define MODE 0\n#define PATTERN 1\n",
      "#define MODE 0\n#define PATTERN 2\n", "#define MODE 0\n#define PATTERN 3\n",
      "#define MODE 0\n#define PATTERN 4\n", "#define MODE 2\n#define PATTERN 0\n",
      "#define MODE 1\n#define PATTERN 0\n"};
  for (int v = 0; v < kNumVariants; ++v)
    programs_[v] = std::make_unique<ShaderProgram>(shader_dir, "mesh", defines[v]);
  glGenVertexArrays(1, &empty_vao_);
}

Renderer::~Renderer() {
  if (empty_vao_) glDeleteVertexArrays(1, &empty_vao_);
}

const GpuMesh& Renderer::mesh_for(const DrawItem& d) {
  switch (d.shape) {
    case Shape::kSphere:
      return d.model.col(0).head<3>().norm() < kSmallSphere ? small_sphere_ : sphere_;
    case Shape::kCylinder:
      return cylinder_;
    case Shape::kCone:
      return cone_;
    case Shape::kFloor:
      return floor_;
    default:
      break;
  }
  const auto key = std::make_tuple(static_cast<int>(d.shape), d.params[0], d.params[1], d.params[2],
                                   d.params[3]);
  auto it = sized_.find(key);
  if (it != sized_.end()) return it->second;
  MeshData data;
  if (d.shape == Shape::kCapsule) data = capsule_mesh(d.params[0], d.params[1]);
  if (d.shape == Shape::kTorus) data = torus_mesh(d.params[0]);
  if (d.shape == Shape::kRoundedBox) data = rounded_box_mesh(d.params.head<3>(), d.params[3]);
  return sized_.emplace(key, GpuMesh(data)).first->second;
}

Renderer::Variant Renderer::lit_variant(const DrawItem& d) {
  if (d.look == Look::kGlow) return kGlow;
  switch (d.pattern) {
    case Pattern::kBall:
      return kLitBall;
    case Pattern::kDial:
      return kLitDial;
    case Pattern::kFloor:
      return kFloor;
    case Pattern::kGhost:
      return kGhost;
    default:
      return kLitPlain;
  }
}

void Renderer::draw_item(const DrawItem& d, Variant v, const Eigen::Matrix4f& extra) {
  ShaderProgram& p = *programs_[v];
  if (current_ != &p) {
    p.use();
    current_ = &p;
  }
  p.set("u_model", Eigen::Matrix4f(extra * d.model));
  p.set("u_normal_matrix", Eigen::Matrix3f(d.model.topLeftCorner<3, 3>().inverse().transpose()));
  p.set("u_color", v == kFlat ? kShadowColor : d.color);
  p.set("u_color2", d.color2);
  p.set("u_specular", specular_of(d));
  mesh_for(d).draw();
}

void Renderer::set_alpha_scale(float a) {
  for (auto& p : programs_) {
    p->use();
    p->set("u_alpha_scale", a);
  }
  current_ = nullptr;
}

void Renderer::render(const std::vector<DrawItem>& items, const OrbitCamera& camera,
                      const Viewport& vp, bool shadows) {
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glStencilMask(0xff);
  glClearStencil(0);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  const Eigen::Matrix4f view_proj =
      (camera.projection(static_cast<double>(vp.width) / vp.height) * camera.view()).cast<float>();
  const Eigen::Vector3f eye = camera.eye().cast<float>();
  for (auto& p : programs_) {
    p->use();
    p->set("u_view_proj", view_proj);
    p->set("u_eye", eye);
    p->set("u_light_dir", kLightDir);
    p->set("u_fog_color", Eigen::Vector3f(kSkyBottom[0], kSkyBottom[1], kSkyBottom[2]));
    p->set("u_alpha_scale", 1.0f);
  }
  current_ = nullptr;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  // Floor first, then shadows on it.
  for (const DrawItem& d : items) {
    if (d.shape == Shape::kFloor) draw_item(d, lit_variant(d));
  }
  if (shadows) {
    // The stencil lets each floor pixel darken once, however many shadows overlap there.
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);
    const Eigen::Matrix4f project = shadow_projection(kLightDir, kShadowHeight);
    for (const DrawItem& d : items) {
      if (d.casts_shadow && d.shape != Shape::kFloor) draw_item(d, kFlat, project);
    }
    glDisable(GL_STENCIL_TEST);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
  }

  // Opaque items, then the hidden parts of contacts, forces and gizmos faintly ("x-ray",
  // tested against everything else before they are drawn themselves), then those items.
  const auto opaque = [](const DrawItem& d) {
    return d.shape != Shape::kFloor && d.color.w() >= 1;
  };
  for (const DrawItem& d : items) {
    if (opaque(d) && !d.xray) draw_item(d, lit_variant(d));
  }
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_GREATER);
  set_alpha_scale(kXrayAlpha);
  for (const DrawItem& d : items) {
    if (d.xray) draw_item(d, lit_variant(d));
  }
  set_alpha_scale(1.0f);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  for (const DrawItem& d : items) {
    if (opaque(d) && d.xray) draw_item(d, lit_variant(d));
  }

  // Sky where nothing was drawn: at the far plane with the depth test, so covered pixels
  // are not shaded twice (software GL is fill-bound).
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_LEQUAL);
  sky_program_.use();
  current_ = nullptr;
  sky_program_.set("u_top", Eigen::Vector3f(kSkyTop[0], kSkyTop[1], kSkyTop[2]));
  sky_program_.set("u_bottom", Eigen::Vector3f(kSkyBottom[0], kSkyBottom[1], kSkyBottom[2]));
  glBindVertexArray(empty_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);

  // Translucent items back to front; each lays down its depth first so only its nearest
  // surface blends (no inner faces showing through).
  std::vector<const DrawItem*> clear;
  for (const DrawItem& d : items) {
    if (d.shape != Shape::kFloor && d.color.w() < 1) clear.push_back(&d);
  }
  const auto depth = [&](const DrawItem* d) {
    return (d->model.block<3, 1>(0, 3) - eye).squaredNorm();
  };
  std::sort(clear.begin(), clear.end(),
            [&](const DrawItem* a, const DrawItem* b) { return depth(a) > depth(b); });
  glEnable(GL_BLEND);
  for (const DrawItem* d : clear) {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_item(*d, lit_variant(*d));
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_LEQUAL);
    draw_item(*d, lit_variant(*d));
    glDepthFunc(GL_LESS);
  }

  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  glUseProgram(0);
  current_ = nullptr;
}

}  // namespace fg::viewer
