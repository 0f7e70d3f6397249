#include "app/viewer/session/scene.h"

#include <algorithm>
#include <cmath>

#include "app/viewer/interaction/object_spring.h"
#include "engine/tasks/box.h"

namespace fg::viewer {

namespace {

using Eigen::Vector3d;
using Eigen::Vector4f;

const Vector4f kSkin(0.90f, 0.71f, 0.59f, 1.0f);
const Vector4f kForearm(0.86f, 0.66f, 0.55f, 1.0f);
const Vector4f kNail(0.97f, 0.84f, 0.80f, 1.0f);
const Vector4f kDial(0.30f, 0.40f, 0.50f, 1.0f);
const Vector4f kStand(0.55f, 0.57f, 0.60f, 1.0f);
const Vector4f kScenery(0.72f, 0.80f, 0.82f, 1.0f);
// Paper Fig. 4: current state in red, desired (goal) in yellow.
const Vector4f kCurrent(0.88f, 0.16f, 0.12f, 1.0f);
const Vector4f kGoal(1.0f, 0.82f, 0.10f, 1.0f);
const Vector4f kWhite(0.96f, 0.96f, 0.93f, 1.0f);
const Vector4f kHighlight(1.0f, 1.0f, 0.75f, 1.0f);
// A small package: cardboard with printed labels.
const Vector4f kCardboard(0.80f, 0.64f, 0.42f, 1.0f);
const Vector4f kInk(0.12f, 0.10f, 0.09f, 1.0f);
const Vector4f kGhostColor(1.0f, 0.84f, 0.1f, 0.6f);
const std::array<Vector4f, 3> kAxisColors = {Vector4f(0.92f, 0.32f, 0.30f, 1),
                                             Vector4f(0.35f, 0.80f, 0.35f, 1),
                                             Vector4f(0.35f, 0.50f, 0.98f, 1)};
constexpr float kHandAlphaTransparent = 0.35f;

Eigen::Matrix4f model(const Eigen::Isometry3d& pose, const Vector3d& scale = Vector3d::Ones()) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = pose.linear() * scale.asDiagonal();
  m.block<3, 1>(0, 3) = pose.translation();
  return m.cast<float>();
}

Eigen::Isometry3d frame_z_along(const Vector3d& origin, const Vector3d& dir) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), dir).toRotationMatrix();
  p.translation() = origin;
  return p;
}

Eigen::Isometry3d at(const Vector3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  return t;
}

DrawItem item(Shape shape, const Eigen::Matrix4f& m, const Vector4f& color) {
  DrawItem d;
  d.shape = shape;
  d.model = m;
  d.color = color;
  return d;
}

DrawItem sphere(const Vector3d& c, double r, const Vector4f& color) {
  return item(Shape::kSphere, model(at(c), Vector3d::Constant(r)), color);
}

// Unit cylinder stretched between a and b.
DrawItem rod_between(const Vector3d& a, const Vector3d& b, double r, const Vector4f& color) {
  const Vector3d d = b - a;
  return item(Shape::kCylinder,
              model(frame_z_along((a + b) / 2, d.normalized()), Vector3d(r, r, d.norm())), color);
}

// Shaft plus cone head from `from` to `to`.
void arrow(std::vector<DrawItem>& out, const Vector3d& from, const Vector3d& to, double r,
           const Vector4f& color, bool xray) {
  const Vector3d d = to - from;
  const double len = d.norm();
  if (len < 1e-6) return;
  const double head = std::min(0.45 * len, 5.0 * r);
  const Vector3d neck = to - d / len * head;
  DrawItem shaft = rod_between(from, neck, r, color);
  DrawItem tip = item(Shape::kCone,
                      model(frame_z_along(neck, d / len), Vector3d(2.2 * r, 2.2 * r, head)), color);
  for (DrawItem* i : {&shaft, &tip}) {
    i->xray = xray;
    i->casts_shadow = false;
    out.push_back(*i);
  }
}

DrawItem torus(const Ring& ring, double tube, const Vector4f& color) {
  DrawItem d =
      item(Shape::kTorus,
           model(frame_z_along(ring.centre, ring.axis), Vector3d::Constant(ring.radius)), color);
  d.params = Vector4f(static_cast<float>(tube / ring.radius), 0, 0, 0);
  return d;
}

DrawItem gizmo_part(DrawItem d, bool hot) {
  if (hot) d.color = kHighlight;
  d.look = Look::kGlow;
  d.xray = true;
  d.casts_shadow = false;
  return d;
}

void add_hand(std::vector<DrawItem>& out, const Simulation& sim, bool transparent) {
  const HandModel& hand = sim.hand();
  const Eigen::Isometry3d& H = sim.hand_to_world();
  const float alpha = transparent ? kHandAlphaTransparent : 1.0f;
  const auto skin = [&](Vector4f c) {
    c.w() = alpha;
    return c;
  };
  const Vector3d h = hand.palm_half_extents;
  DrawItem palm = item(Shape::kRoundedBox, model(H), skin(kSkin));
  palm.params =
      Vector4f(h.x(), h.y(), h.z(), static_cast<float>(0.85 * std::min({h.x(), h.y(), h.z()})));
  out.push_back(palm);

  // Decoration, not simulated: a short forearm behind the palm so the hand reads as a hand.
  Eigen::Isometry3d arm = Eigen::Isometry3d::Identity();
  arm.linear().col(0) = H.linear().col(1);
  arm.linear().col(1) = H.linear().col(2);
  arm.linear().col(2) = -H.linear().col(0);
  const double arm_length = 0.09;
  // Thinner than the palm and sunk into it, so its end disc never shows past the palm's edges.
  const double sunk = 0.02;
  arm.translation() = H * Vector3d(-h.x() - arm_length / 2 + sunk, 0, 0);
  out.push_back(item(Shape::kCylinder, model(arm, Vector3d(0.72 * h.y(), 0.9 * h.z(), arm_length)),
                     skin(kForearm)));

  for (int f = 0; f < kNumFingers; ++f) {
    for (int s = 0; s < kSegmentsPerFinger; ++s) {
      const SegmentSpec& seg = hand.fingers[f].segments[s];
      const Eigen::Isometry3d pose = sim.segment_pose(f, s);
      DrawItem c = item(Shape::kCapsule, model(pose), skin(kSkin));
      c.params = Vector4f(static_cast<float>(seg.radius), static_cast<float>(seg.length), 0, 0);
      out.push_back(c);
      if (s == kSegmentsPerFinger - 1) {
        // A nail on the back (-z is dorsal) of each fingertip shows which way the finger faces.
        const Vector3d p = pose * Vector3d(seg.length - 1.25 * seg.radius, 0, -0.72 * seg.radius);
        Eigen::Isometry3d n = pose;
        n.translation() = p;
        DrawItem nail =
            item(Shape::kSphere,
                 model(n, Vector3d(0.95 * seg.radius, 0.72 * seg.radius, 0.32 * seg.radius)),
                 skin(kNail));
        nail.casts_shadow = false;
        out.push_back(nail);
      }
    }
  }
}

// Pips of face `face` (1..6) as on a die, on a grid of three by three across the face.
std::vector<std::array<int, 2>> die_pips(int face) {
  switch (face) {
    case 1:
      return {{0, 0}};
    case 2:
      return {{-1, -1}, {1, 1}};
    case 3:
      return {{-1, -1}, {0, 0}, {1, 1}};
    case 4:
      return {{-1, -1}, {-1, 1}, {1, -1}, {1, 1}};
    case 5:
      return {{-1, -1}, {-1, 1}, {0, 0}, {1, -1}, {1, 1}};
    default:
      return {{-1, -1}, {-1, 0}, {-1, 1}, {1, -1}, {1, 0}, {1, 1}};
  }
}

// A box of edge lengths `size` at `pose` with its faces' labels: pips as on a die (face 1's
// red), flat discs just above each face, so a person can tell its orientations apart.
void add_box(std::vector<DrawItem>& out, const Eigen::Isometry3d& pose, const Vector3d& size,
             const Vector4f& color, const Vector4f& pip_color, Pattern pattern) {
  const Vector3d half = size / 2;
  DrawItem box = item(Shape::kRoundedBox, model(pose), color);
  box.params = Vector4f(static_cast<float>(half.x()), static_cast<float>(half.y()),
                        static_cast<float>(half.z()), static_cast<float>(0.08 * half.minCoeff()));
  box.pattern = pattern;
  box.casts_shadow = pattern != Pattern::kGhost;
  out.push_back(box);
  for (int face = 1; face <= 6; ++face) {
    const Vector3d n = box_face_normal(face);
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double spacing = 0.28 * std::min(size[u], size[v]);
    const double radius = 0.09 * std::min(size[u], size[v]);
    for (const auto& [a, b] : die_pips(face)) {
      Vector3d local = n * half[axis];
      local[u] += a * spacing;
      local[v] += b * spacing;
      Eigen::Isometry3d at_face = pose * frame_z_along(local, n);
      Vector4f c = face == 1 ? Vector4f(0.80f, 0.12f, 0.10f, pip_color.w()) : pip_color;
      DrawItem pip =
          item(Shape::kSphere, model(at_face, Vector3d(radius, radius, 0.15 * radius)), c);
      pip.casts_shadow = false;
      out.push_back(pip);
    }
  }
}

void add_object(std::vector<DrawItem>& out, const Simulation& sim, const GizmoFrame& frame) {
  const TaskConfig& tc = sim.task().config();
  const Eigen::Isometry3d pose = sim.object_pose();
  const auto cylinder = [](const SceneryCylinder& c, const Vector4f& color) {
    return item(Shape::kCylinder, model(c.pose, Vector3d(c.radius, c.radius, c.length)), color);
  };
  for (const SceneryCylinder& c : sim.scenery_cylinders()) out.push_back(cylinder(c, kScenery));
  // What the task's object stands on (a knob's stand), drawn only.
  for (const SceneryCylinder& c : sim.decoration_cylinders()) out.push_back(cylinder(c, kStand));
  if (frame.angle_goal) {
    DrawItem dial =
        item(Shape::kCylinder,
             model(pose, Vector3d(tc.object_radius, tc.object_radius, frame.object_height)), kDial);
    dial.pattern = Pattern::kDial;
    dial.color2 = kCurrent;
    out.push_back(dial);
  } else if (const Vector3d* size = sim.task().box_size()) {
    add_box(out, pose, *size, kCardboard, kInk, Pattern::kPlain);
  } else {
    DrawItem sphere =
        item(Shape::kSphere, model(pose, Vector3d::Constant(tc.object_radius)), kCurrent);
    sphere.pattern = Pattern::kBall;
    sphere.color2 = kWhite;
    out.push_back(sphere);
  }
}

// Rods along a body's three local axes from its centre out past its surface, tipped by dots.
void add_triad(std::vector<DrawItem>& out, const Eigen::Isometry3d& pose, double radius,
               const Vector4f& color, double rod) {
  for (int i = 0; i < 3; ++i) {
    const Vector3d tip = pose * (Vector3d::Unit(i) * 1.45 * radius);
    out.push_back(gizmo_part(rod_between(pose.translation(), tip, rod, color), false));
    out.push_back(gizmo_part(sphere(tip, 2.4 * rod, color), false));
  }
}

void add_gizmo(std::vector<DrawItem>& out, const Episode& episode, const GoalGizmo& gizmo,
               const GizmoState& st) {
  const GizmoFrame& fr = gizmo.frame();
  const Goal& goal = episode.goal();
  const auto hot = [&](GizmoHandle h) { return st.hovered == h || st.active == h; };
  if (fr.angle_goal) {
    const Ring& ring = fr.angle_ring;
    out.push_back(
        gizmo_part(torus(ring, GoalGizmo::kTubeRadius, kGoal), hot(GizmoHandle::kAngleRing)));
    // Current angle (red) and goal (yellow), each a spoke from the axis to the ring.
    const Vector3d cur = ring.point_at(episode.sim().object_state().angle);
    out.push_back(gizmo_part(rod_between(ring.centre, cur, 0.0009, kCurrent), false));
    out.push_back(gizmo_part(sphere(cur, 0.0045, kCurrent), false));
    const Vector3d g = gizmo.angle_marker(goal);
    out.push_back(gizmo_part(rod_between(ring.centre, g, 0.0011, kGoal), false));
    const bool h = hot(GizmoHandle::kAngleMarker);
    out.push_back(gizmo_part(sphere(g, GoalGizmo::kMarkerRadius * (h ? 1.25 : 1.0), kGoal), h));
    return;
  }
  // Ghost object at the goal (a yellow shell, clear in the middle; a box with its labels) and two
  // orientation triads: the goal's in yellow at the goal, the object's own in red, so the two
  // orientations compare at a glance.
  const Eigen::Isometry3d gp = gizmo.ghost_pose(goal);
  if (const Vector3d* size = episode.sim().task().box_size()) {
    add_box(out, gp, 1.03 * *size, kGhostColor, Vector4f(0.45f, 0.32f, 0.02f, 0.8f),
            Pattern::kGhost);
  } else {
    DrawItem ghost =
        item(Shape::kSphere, model(gp, Vector3d::Constant(1.03 * fr.object_radius)), kGhostColor);
    ghost.pattern = Pattern::kGhost;
    ghost.casts_shadow = false;
    out.push_back(ghost);
  }
  add_triad(out, gp, fr.object_radius, kGoal, 0.0014);
  add_triad(out, episode.sim().object_pose(), fr.object_radius, kCurrent, 0.0010);
  for (int i = 0; i < 3; ++i) {
    const auto rot = static_cast<GizmoHandle>(static_cast<int>(GizmoHandle::kRotate0) + i);
    const auto mov = static_cast<GizmoHandle>(static_cast<int>(GizmoHandle::kMove0) + i);
    out.push_back(gizmo_part(
        torus(gizmo.rotation_ring(i, goal), GoalGizmo::kTubeRadius, kAxisColors[i]), hot(rot)));
    if (!gizmo.has_move_arrow(i)) continue;
    const auto a = gizmo.move_arrow(i, goal);
    std::vector<DrawItem> parts;
    arrow(parts, a[0], a[1], 0.0014, kAxisColors[i], true);
    for (DrawItem& p : parts) out.push_back(gizmo_part(p, hot(mov)));
  }
}

void add_contacts(std::vector<DrawItem>& out, const Simulation& sim, const ViewToggles& t) {
  for (const Contact& c : sim.contacts()) {
    const Vector4f color = c.on_back ? Vector4f(1.0f, 0.2f, 0.8f, 1.0f) : finger_color(c.finger);
    if (t.contacts) {
      DrawItem d = sphere(c.position, 0.0022, color);
      d.xray = true;
      d.casts_shadow = false;
      out.push_back(d);
    }
    if (t.forces && c.force.norm() > 1e-3) {
      // Force on the object at the contact, scaled; long arrows are capped to stay readable.
      const double len = std::min(0.08, c.force.norm() * t.force_scale);
      arrow(out, c.position, c.position + c.force.normalized() * len, 0.0011, color, true);
    }
  }
}

}  // namespace

Eigen::Vector4f finger_color(int f) {
  static const std::array<Vector4f, kNumFingers> colors = {
      Vector4f(0.25f, 0.55f, 0.95f, 1), Vector4f(0.20f, 0.75f, 0.40f, 1),
      Vector4f(0.98f, 0.55f, 0.15f, 1), Vector4f(0.70f, 0.40f, 0.92f, 1),
      Vector4f(0.10f, 0.78f, 0.82f, 1)};
  if (f < 0 || f >= kNumFingers) return Vector4f(0.95f, 0.95f, 0.95f, 1);
  return colors[f];
}

std::vector<DrawItem> build_scene(const Episode& episode, const GoalGizmo& gizmo,
                                  const ViewToggles& toggles, const GizmoState& gizmo_state) {
  std::vector<DrawItem> out;
  const Simulation& sim = episode.sim();
  DrawItem floor =
      item(Shape::kFloor, Eigen::Matrix4f::Identity(), Vector4f(0.80f, 0.82f, 0.84f, 1));
  floor.pattern = Pattern::kFloor;
  floor.color2 = Vector4f(0.64f, 0.67f, 0.71f, 1);
  floor.casts_shadow = false;
  out.push_back(floor);
  add_object(out, sim, gizmo.frame());
  add_hand(out, sim, toggles.transparent_hand);
  if (toggles.goal_gizmo) add_gizmo(out, episode, gizmo, gizmo_state);
  add_contacts(out, sim, toggles);
  return out;
}

std::optional<Eigen::Vector3d> pick_surface(const Episode& episode, const Ray& ray) {
  const Simulation& sim = episode.sim();
  std::optional<double> best;
  const auto keep = [&](std::optional<double> t) {
    if (t && (!best || *t < *best)) best = t;
  };
  keep(intersect_object(ray, pull_object(sim.task()), sim.object_pose()));
  keep(intersect_box(ray, sim.hand_to_world(), sim.hand().palm_half_extents));
  for (int f = 0; f < kNumFingers; ++f) {
    for (int s = 0; s < kSegmentsPerFinger; ++s) {
      const SegmentSpec& seg = sim.hand().fingers[f].segments[s];
      const Eigen::Isometry3d p = sim.segment_pose(f, s);
      keep(intersect_capsule(ray, p * Vector3d(seg.radius, 0, 0),
                             p * Vector3d(seg.length - seg.radius, 0, 0), seg.radius));
    }
  }
  keep(intersect_plane(ray, Vector3d::Zero(), Vector3d::UnitZ()));
  if (!best) return std::nullopt;
  return ray.at(*best);
}

OrbitCamera default_camera(const Simulation& sim) {
  const Eigen::Isometry3d& H = sim.hand_to_world();
  const BodyState& b = sim.initial_snapshot().bodies[kNumSegments];
  const Vector3d object(b.position[0], b.position[1], b.position[2]);
  OrbitCamera c;
  c.target = 0.5 * (H.translation() + object) + H.linear() * Vector3d(0.015, 0, 0);
  // Palm down over a dial: from in front of the fingertips on the thumb side. Palm up under a
  // ball: from the thumb side, where the fingers do not hide the ball.
  const bool palm_up = H.linear().col(2).z() > 0;
  Vector3d d = palm_up ? 0.3 * H.linear().col(0) + 1.0 * H.linear().col(1)
                       : 0.8 * H.linear().col(0) + 0.6 * H.linear().col(1);
  d.z() = 0;
  c.yaw = std::atan2(d.y(), d.x());
  c.pitch = palm_up ? 0.45 : 0.32;
  c.distance = palm_up ? 0.34 : 0.36;
  return c;
}

}  // namespace fg::viewer
