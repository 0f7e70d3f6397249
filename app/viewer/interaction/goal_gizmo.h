#pragma once
// Goal gizmos (paper Fig. 4: desired in yellow, current in red) as pure geometry: where the
// handles are for a goal, which handle a pick ray hits, and the goal a drag produces. No GL,
// so the input mapping is unit-tested without a window. An angle goal (the knob, the jar): a
// marker on a ring around the dial's axis. A pose goal (the ball): a ghost of the object at the
// goal with one rotation ring and one translation arrow per hand-frame axis. Dragged goals are
// clamped into the task's goal range.

#include <array>

#include <Eigen/Geometry>

#include "app/viewer/interaction/camera.h"
#include "engine/simulation.h"
#include "engine/task.h"

namespace fg::viewer {

/// A circle in 3D: angle 0 at `zero_dir`, positive angles right-handed about `axis`.
struct Ring {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d zero_dir = Eigen::Vector3d::UnitX();
  double radius = 0.05;

  /// Point of the ring at `angle` (rad).
  Eigen::Vector3d point_at(double angle) const;
  /// Angle (-pi, pi] of point p projected into the ring's plane.
  double angle_of(const Eigen::Vector3d& p) const;
};

/// What a gizmo handle is.
enum class GizmoHandle {
  kNone,
  kAngleMarker,
  kAngleRing,
  kRotate0,
  kRotate1,
  kRotate2,
  kMove0,
  kMove1,
  kMove2
};

/// Fixed frame of a task's gizmo, taken from the simulation's start state (world frame).
struct GizmoFrame {
  /// The task's goal is an angle about the object's axis (a ring), else a pose (rings and
  /// arrows); see GoalKind.
  bool angle_goal = true;
  /// Hand frame in the world; a pose goal's rings and arrows follow its axes.
  Eigen::Isometry3d hand_to_world = Eigen::Isometry3d::Identity();
  /// Object at its start: position and rotation (cylinder: local z is the axis).
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d start_rotation = Eigen::Matrix3d::Identity();
  double object_radius = 0.03;
  double object_height = 0.03;
  /// Goal range of the task.
  double angle_min = -M_PI, angle_max = M_PI;
  double max_rotation = M_PI / 2, max_offset = 0.01;
  /// Pose goal: offsets lie in the plane with this normal (hand frame).
  Eigen::Vector3d palm_normal = Eigen::Vector3d::UnitZ();
  /// A box's edge lengths (m; zero for any other object): its ghost sits where the box rests in
  /// the goal's orientation (box_goal_position, as the task's goal_position).
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  /// Angle goal: the ring the goal marker slides on.
  Ring angle_ring;
};

/// The gizmo frame of a simulation's task, from its initial state.
GizmoFrame gizmo_frame(const Simulation& sim);

/// Angle goal clamped into the task's range.
double clamp_goal_angle(const GizmoFrame& frame, double angle);
/// Pose goal with its offset projected onto the palm plane, rotation and offset scaled back into
/// the task's range.
Goal clamp_pose_goal(const GizmoFrame& frame, const Goal& goal);

/// Handles of a goal and the drag that edits it.
class GoalGizmo {
 public:
  /// Sizes of the handles (m) and the pick tolerance (px).
  static constexpr double kMarkerRadius = 0.007;
  static constexpr double kTubeRadius = 0.0012;
  static constexpr double kPickPixels = 8.0;

  /// Uses the task's frame for every later call.
  explicit GoalGizmo(const GizmoFrame& frame) : frame_(frame) {}

  /// The task's fixed frame.
  const GizmoFrame& frame() const { return frame_; }

  /// Angle goal: where the goal marker is (on the ring).
  Eigen::Vector3d angle_marker(const Goal& goal) const {
    return frame_.angle_ring.point_at(goal.angle);
  }
  /// Pose goal: world pose of the ghost object at the goal (rotation applied to the start
  /// orientation).
  Eigen::Isometry3d ghost_pose(const Goal& goal) const;
  /// Pose goal: rotation ring i (about hand axis i) around the ghost.
  Ring rotation_ring(int i, const Goal& goal) const;
  /// Pose goal: translation arrow i (along hand axis i) from its base to its tip.
  std::array<Eigen::Vector3d, 2> move_arrow(int i, const Goal& goal) const;
  /// Whether hand axis i gets a move arrow: not when it runs (nearly) along the palm normal,
  /// where a goal cannot move.
  bool has_move_arrow(int i) const;

  /// The handle the ray hits first; `metres_per_pixel` at the gizmo turns kPickPixels into metres.
  GizmoHandle pick(const Ray& ray, const Goal& goal, double metres_per_pixel) const;

  /// Starts dragging the picked handle; false when the ray hits none. A click on the angle
  /// ring away from the marker moves the goal there.
  bool begin_drag(const Ray& ray, const Goal& goal, double metres_per_pixel);
  /// The goal for the cursor's current ray (clamped); the goal at the start when the ray
  /// misses the drag plane.
  Goal drag_to(const Ray& ray);
  /// Ends the drag.
  void end_drag() { active_ = GizmoHandle::kNone; }
  /// The handle being dragged (kNone when idle).
  GizmoHandle active() const { return active_; }

 private:
  GizmoFrame frame_;
  GizmoHandle active_ = GizmoHandle::kNone;
  Goal start_goal_;
  Goal last_goal_;
  // Ring drags: the angle the cursor was last at and the unwrapped angle turned so far.
  double last_angle_ = 0;
  double turned_ = 0;
  // Arrow drags: where on the axis the drag started.
  double start_u_ = 0;
  Eigen::Vector3d drag_origin_ = Eigen::Vector3d::Zero();
};

}  // namespace fg::viewer
