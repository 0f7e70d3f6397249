#pragma once
// What the 3D view shows, as a flat list of draw items built from the episode: no GL here,
// so the scene content can be checked in tests and the renderer only turns items into pixels.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "app/viewer/interaction/camera.h"
#include "app/viewer/interaction/goal_gizmo.h"
#include "app/viewer/session/settings.h"
#include "engine/episode.h"

namespace fg::viewer {

/// Mesh kinds. Unit meshes are scaled by the model matrix; the others are built (and cached by
/// the renderer) for the sizes in DrawItem::params.
enum class Shape {
  kSphere,      // unit radius
  kCylinder,    // unit radius, z in [-0.5, 0.5], capped
  kCone,        // unit base radius at z = 0, apex at z = 1
  kFloor,       // 4 m square at z = 0
  kCapsule,     // params: radius, joint-to-tip length; along +x from 0 to length
  kTorus,       // params: tube radius / ring radius; unit ring radius about z
  kRoundedBox,  // params: half extents x, y, z and edge radius
};

/// Procedural surface markings, computed in the fragment shader from mesh coordinates.
/// kGhost: translucent in the middle, opaque towards the silhouette (goal objects).
enum class Pattern { kPlain = 0, kBall = 1, kDial = 2, kFloor = 3, kGhost = 4 };

/// How an item is lit and layered.
enum class Look {
  kLit,   // shaded, depth-tested
  kGlow,  // unlit bright colour (gizmos), depth-tested
};

/// One mesh instance to draw.
struct DrawItem {
  Shape shape = Shape::kSphere;
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  /// Base colour; alpha < 1 makes the item translucent.
  Eigen::Vector4f color = Eigen::Vector4f::Ones();
  /// Second colour of the pattern (ball gores, dial pointer).
  Eigen::Vector4f color2 = Eigen::Vector4f::Ones();
  Pattern pattern = Pattern::kPlain;
  Look look = Look::kLit;
  Eigen::Vector4f params = Eigen::Vector4f::Zero();
  bool casts_shadow = true;
  /// Also drawn faintly where it is hidden behind other geometry (contacts, forces, gizmos).
  bool xray = false;
};

/// Colour of finger f (index..thumb) in bars, contact points and force arrows; palm for kPalm.
Eigen::Vector4f finger_color(int f);

/// Goal handle highlighting.
struct GizmoState {
  GizmoHandle hovered = GizmoHandle::kNone;
  GizmoHandle active = GizmoHandle::kNone;
};

/// All items of the current state: floor, hand, object, goal gizmo, contacts and forces.
std::vector<DrawItem> build_scene(const Episode& episode, const GoalGizmo& gizmo,
                                  const ViewToggles& toggles, const GizmoState& gizmo_state);

/// First point of the hand, object or floor the ray hits (double-click centring).
std::optional<Eigen::Vector3d> pick_surface(const Episode& episode, const Ray& ray);

/// A camera framing the hand and object of this task.
OrbitCamera default_camera(const Simulation& sim);

}  // namespace fg::viewer
