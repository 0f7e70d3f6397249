#include "app/viewer/interaction/goal_gizmo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace fg::viewer {

namespace {

constexpr int kRingSegments = 96;
// Pose-goal handles, relative to the object's radius, and the arrow's length and pick radius
// (m).
constexpr double kRotationRingScale = 1.3;
constexpr double kArrowGapScale = 1.4;
constexpr double kArrowLength = 0.022;
constexpr double kArrowPickRadius = 0.0025;
// Drag planes seen closer to edge-on than this (|cos|) give unstable angles: ignore the motion.
constexpr double kGrazingCos = 0.05;
// A hand axis within about 25 degrees of the palm normal gets no move arrow.
constexpr double kNormalAxisCos = 0.9;

struct Hit {
  GizmoHandle handle = GizmoHandle::kNone;
  double t = std::numeric_limits<double>::infinity();
};

void consider(Hit& best, GizmoHandle h, std::optional<double> t) {
  if (t && *t < best.t) best = Hit{h, *t};
}

// The ray parameter where it passes within `reach` of the ring's tube, if it does.
std::optional<double> ring_hit(const Ray& ray, const Ring& ring, double reach) {
  std::optional<double> best;
  double best_d = reach;
  Eigen::Vector3d prev = ring.point_at(0);
  for (int k = 1; k <= kRingSegments; ++k) {
    const Eigen::Vector3d next = ring.point_at(2 * M_PI * k / kRingSegments);
    const RaySegmentApproach a = closest_approach(ray, prev, next);
    if (a.distance <= best_d) {
      best_d = a.distance;
      best = a.t;
    }
    prev = next;
  }
  return best;
}

// Where the ray meets the ring's plane; nullopt when the plane is seen edge-on or behind.
std::optional<Eigen::Vector3d> on_ring_plane(const Ray& ray, const Ring& ring) {
  if (std::abs(ray.direction.dot(ring.axis)) < kGrazingCos) return std::nullopt;
  const auto t = intersect_plane(ray, ring.centre, ring.axis);
  if (!t) return std::nullopt;
  return ray.at(*t);
}

bool is_rotate(GizmoHandle h) {
  return h == GizmoHandle::kRotate0 || h == GizmoHandle::kRotate1 || h == GizmoHandle::kRotate2;
}
bool is_move(GizmoHandle h) {
  return h == GizmoHandle::kMove0 || h == GizmoHandle::kMove1 || h == GizmoHandle::kMove2;
}
int axis_of(GizmoHandle h) {
  if (is_rotate(h)) return static_cast<int>(h) - static_cast<int>(GizmoHandle::kRotate0);
  return static_cast<int>(h) - static_cast<int>(GizmoHandle::kMove0);
}

}  // namespace

Eigen::Vector3d Ring::point_at(double angle) const {
  const Eigen::Vector3d y = axis.cross(zero_dir);
  return centre + radius * (std::cos(angle) * zero_dir + std::sin(angle) * y);
}

double Ring::angle_of(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - centre;
  return std::atan2(d.dot(axis.cross(zero_dir)), d.dot(zero_dir));
}

GizmoFrame gizmo_frame(const Simulation& sim) {
  const Task& task = sim.task();
  const BodyState& b = sim.initial_snapshot().bodies[kNumSegments];
  GizmoFrame f;
  const AngleGoalSpec* angle = task.angle_goal();
  f.angle_goal = angle != nullptr;
  f.hand_to_world = sim.hand_to_world();
  f.start_position = Eigen::Vector3d(b.position[0], b.position[1], b.position[2]);
  f.start_rotation =
      Eigen::Quaterniond(b.quaternion[0], b.quaternion[1], b.quaternion[2], b.quaternion[3])
          .normalized()
          .toRotationMatrix();
  f.object_radius = task.config().object_radius;
  if (const PoseGoalSpec* pose = task.pose_goal()) {
    f.max_rotation = pose->max_rotation;
    f.max_offset = pose->max_offset;
    f.palm_normal = pose->palm_normal;
  }
  if (const Eigen::Vector3d* size = task.box_size()) f.box_size = *size;
  if (angle) {
    f.object_height = angle->height;
    f.angle_min = angle->min;
    f.angle_max = angle->max;
    // The hinge turns the dial about its local z; angle 0 is the dial's local x at the start.
    Ring& r = f.angle_ring;
    r.axis = (f.hand_to_world.linear() * angle->axis).normalized();
    r.zero_dir =
        (f.start_rotation.col(0) - f.start_rotation.col(0).dot(r.axis) * r.axis).normalized();
    // On the dial's face away from the hand, where the fingers do not cover it.
    const double side =
        (f.hand_to_world.translation() - f.start_position).dot(r.axis) > 0 ? -1.0 : 1.0;
    r.centre = f.start_position + side * r.axis * (angle->height / 2);
    r.radius = 1.5 * f.object_radius;
  }
  return f;
}

double clamp_goal_angle(const GizmoFrame& frame, double angle) {
  return std::clamp(angle, frame.angle_min, frame.angle_max);
}

Goal clamp_pose_goal(const GizmoFrame& frame, const Goal& goal) {
  Goal g = goal;
  const Eigen::AngleAxisd aa(goal.rotation.normalized());  // angle in [0, pi]
  g.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(std::min(aa.angle(), frame.max_rotation), aa.axis()));
  g.offset -= frame.palm_normal * frame.palm_normal.dot(g.offset);
  if (g.offset.norm() > frame.max_offset) g.offset *= frame.max_offset / g.offset.norm();
  return g;
}

Eigen::Isometry3d GoalGizmo::ghost_pose(const Goal& goal) const {
  // Goals live in the hand frame: world rotation = H g H^T R_start (engine/simulation.cpp).
  const Eigen::Matrix3d H = frame_.hand_to_world.linear();
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() =
      H * goal.rotation.normalized().toRotationMatrix() * H.transpose() * frame_.start_rotation;
  // A zero box_size (the ball) leaves the offset as it is.
  p.translation() =
      frame_.start_position + H * box_goal_position(frame_.box_size, frame_.palm_normal, goal);
  return p;
}

Ring GoalGizmo::rotation_ring(int i, const Goal& goal) const {
  const Eigen::Matrix3d H = frame_.hand_to_world.linear();
  Ring r;
  r.centre = ghost_pose(goal).translation();
  r.axis = H.col(i);
  r.zero_dir = H.col((i + 1) % 3);
  r.radius = kRotationRingScale * frame_.object_radius;
  return r;
}

std::array<Eigen::Vector3d, 2> GoalGizmo::move_arrow(int i, const Goal& goal) const {
  const Eigen::Vector3d axis = frame_.hand_to_world.linear().col(i);
  const Eigen::Vector3d base =
      ghost_pose(goal).translation() + axis * (kArrowGapScale * frame_.object_radius);
  return {base, base + axis * kArrowLength};
}

bool GoalGizmo::has_move_arrow(int i) const {
  return std::abs(frame_.palm_normal[i]) < kNormalAxisCos;
}

GizmoHandle GoalGizmo::pick(const Ray& ray, const Goal& goal, double metres_per_pixel) const {
  const double tol = kPickPixels * metres_per_pixel;
  Hit best;
  if (frame_.angle_goal) {
    // The marker wins over the ring it sits on.
    if (const auto t = intersect_sphere(ray, angle_marker(goal), kMarkerRadius + tol))
      return GizmoHandle::kAngleMarker;
    consider(best, GizmoHandle::kAngleRing, ring_hit(ray, frame_.angle_ring, kTubeRadius + tol));
    return best.handle;
  }
  for (int i = 0; i < 3; ++i) {
    const auto arrow = move_arrow(i, goal);
    const RaySegmentApproach a = closest_approach(ray, arrow[0], arrow[1]);
    if (has_move_arrow(i) && a.distance <= kArrowPickRadius + tol)
      consider(best, static_cast<GizmoHandle>(static_cast<int>(GizmoHandle::kMove0) + i), a.t);
    consider(best, static_cast<GizmoHandle>(static_cast<int>(GizmoHandle::kRotate0) + i),
             ring_hit(ray, rotation_ring(i, goal), kTubeRadius + tol));
  }
  return best.handle;
}

bool GoalGizmo::begin_drag(const Ray& ray, const Goal& goal, double metres_per_pixel) {
  const GizmoHandle h = pick(ray, goal, metres_per_pixel);
  if (h == GizmoHandle::kNone) return false;
  active_ = h;
  start_goal_ = goal;
  last_goal_ = goal;
  if (h == GizmoHandle::kAngleMarker || h == GizmoHandle::kAngleRing) {
    const Ring& ring = frame_.angle_ring;
    const auto p = on_ring_plane(ray, ring);
    last_angle_ = p ? ring.angle_of(*p) : goal.angle;
    turned_ = goal.angle;
    if (h == GizmoHandle::kAngleRing) {
      // Jump to the clicked angle, taking the turn nearest to the current goal.
      turned_ =
          clamp_goal_angle(frame_, goal.angle + std::remainder(last_angle_ - goal.angle, 2 * M_PI));
      last_goal_.angle = turned_;
    }
  } else if (is_rotate(h)) {
    const Ring ring = rotation_ring(axis_of(h), goal);
    const auto p = on_ring_plane(ray, ring);
    last_angle_ = p ? ring.angle_of(*p) : 0;
    turned_ = 0;
  } else {
    drag_origin_ = ghost_pose(goal).translation();
    start_u_ = closest_on_line(ray, drag_origin_, frame_.hand_to_world.linear().col(axis_of(h)));
  }
  return true;
}

Goal GoalGizmo::drag_to(const Ray& ray) {
  if (active_ == GizmoHandle::kNone) return last_goal_;
  Goal g = start_goal_;
  if (active_ == GizmoHandle::kAngleMarker || active_ == GizmoHandle::kAngleRing) {
    const auto p = on_ring_plane(ray, frame_.angle_ring);
    if (!p) return last_goal_;
    const double a = frame_.angle_ring.angle_of(*p);
    // Unwrap: add the short way round since the last position, so a drag can pass ±pi. The
    // cursor's angle is tracked unclamped, so after pushing past a stop the marker stays at the
    // stop and follows again once the cursor comes back.
    turned_ += std::remainder(a - last_angle_, 2 * M_PI);
    last_angle_ = a;
    g.angle = clamp_goal_angle(frame_, turned_);
  } else if (is_rotate(active_)) {
    const int i = axis_of(active_);
    // The ring stays where the drag began (its centre is the goal position, unchanged here).
    const Ring ring = rotation_ring(i, start_goal_);
    const auto p = on_ring_plane(ray, ring);
    if (!p) return last_goal_;
    const double a = ring.angle_of(*p);
    turned_ += std::remainder(a - last_angle_, 2 * M_PI);
    last_angle_ = a;
    // A world turn about hand axis i is a hand-frame turn about e_i applied after the goal.
    g.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(turned_, Eigen::Vector3d::Unit(i))) *
                 start_goal_.rotation;
    g = clamp_pose_goal(frame_, g);
  } else if (is_move(active_)) {
    const int i = axis_of(active_);
    const Eigen::Vector3d axis = frame_.hand_to_world.linear().col(i);
    // Looking along the axis, the cursor says nothing about the position on it.
    if (std::abs(ray.direction.dot(axis)) > 1 - kGrazingCos * kGrazingCos) return last_goal_;
    const double u = closest_on_line(ray, drag_origin_, axis);
    g.offset = start_goal_.offset + Eigen::Vector3d::Unit(i) * (u - start_u_);
    g = clamp_pose_goal(frame_, g);
  }
  last_goal_ = g;
  return g;
}

}  // namespace fg::viewer
