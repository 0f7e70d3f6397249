#pragma once
// Ctrl+right-drag on the object pulls it with a spring (MuJoCo's perturbation): the grab point
// stays fixed on the object, its target follows the cursor in the plane through the grab point
// facing the camera, and every physics step a spring-damper between them pushes the object.
// No GL here, so the grab and the force are unit-tested without a window.
//
// The spring is scaled by the mass the grab point feels (the ball: its mass along the radius,
// less across it where the ball turns; the knob: its inertia about the hinge over the lever
// squared), so the grab point of a free object responds the same on both tasks: a critically
// damped oscillator at SpringParams::omega. That also keeps the explicit force, applied for one
// whole 17 ms step, stable. Against the knob's dry hinge friction such a spring would have to
// stretch 3 cm at the rim before the dial moved, so for the knob it also carries the friction's
// breakaway force, fading out near the target so the dial stays where it is left.

#include <optional>

#include <Eigen/Geometry>

#include "app/viewer/interaction/camera.h"
#include "engine/simulation.h"
#include "engine/task.h"

namespace fg::viewer {

/// How the pull's spring behaves.
struct SpringParams {
  /// Natural frequency of the grab point (rad/s); critically damped it trails a moving target
  /// by 2 damping_ratio / omega (0.08 s).
  double omega = 25;
  double damping_ratio = 1;
  /// Largest omega * dt: the explicit step is stable below 0.83 at critical damping, so omega
  /// is lowered for long steps (the viewer's 0.017 s step keeps 25 rad/s).
  double max_omega_dt = 0.45;
  /// The force is at most this acceleration times the object's mass (m/s^2): 10 g.
  double max_acceleration = 100;
  /// Hinged object: the friction feed-forward reaches 76 % of the breakaway force at this
  /// stretch along the dial's tangent (m).
  double friction_ramp = 0.002;
};

/// A pull in progress (world frame but for the grab point).
struct ObjectPull {
  /// The grab point in the object's body frame.
  Eigen::Vector3d local_point = Eigen::Vector3d::Zero();
  /// The plane the target moves in: through the grab point as grabbed, facing the camera.
  Eigen::Vector3d plane_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();
  /// Where the spring pulls the grab point.
  Eigen::Vector3d target = Eigen::Vector3d::Zero();

  /// The grab point in the world, for the object at `object_pose`.
  Eigen::Vector3d grab_point(const Eigen::Isometry3d& object_pose) const {
    return object_pose * local_point;
  }
};

/// Pose and velocities of the object (world frame; velocities of its centre).
struct ObjectMotion {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

/// What the pull needs of the task's object: its size and mass, and whether it is a free sphere,
/// a free box or a capped cylinder on a hinge along its local z, with the hinge's dry friction.
struct PullObject {
  double radius = 0.03;
  double mass = 0.1;
  bool hinged = false;
  /// A free box's edge lengths along its local x, y, z (m); zero for any other object.
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  /// The hinged cylinder's height (m) and its hinge's dry friction torque (N·m).
  double height = 0.0;
  double friction_torque = 0.0;
};

/// The task's object: the hinged cylinder of its angle goal (Task::angle_goal), its box
/// (Task::box_size), else a sphere.
PullObject pull_object(const Task& task);

/// Nearest t >= 0 where the ray enters the object at `pose` (sphere, box or capped cylinder).
std::optional<double> intersect_object(const Ray& ray, const PullObject& object,
                                       const Eigen::Isometry3d& pose);

/// A pull at the point where the ray enters the object, target on it; nullopt on a miss.
std::optional<ObjectPull> start_pull(const Ray& ray, const PullObject& object,
                                     const Eigen::Isometry3d& pose);

/// Moves the target to where the ray crosses the pull's plane (kept when it does not).
void move_pull(ObjectPull& pull, const Ray& ray);

/// The mass the point at `offset` from the object's centre feels (kg, world frame): a force f
/// there accelerates it by the inverse of this times f (a pseudo-inverse on a hinge).
Eigen::Matrix3d point_mass(const PullObject& object, const Eigen::Isometry3d& pose,
                           const Eigen::Vector3d& offset);

/// The spring-damper force on the grab point (N, world frame) for a step of `dt` seconds.
Eigen::Vector3d pull_force(const ObjectPull& pull, const PullObject& object,
                           const ObjectMotion& motion, double dt, const SpringParams& params = {});

/// Pushes the simulation's object with the pull's force during its next step; returns the force.
Eigen::Vector3d apply_pull(Simulation& sim, const ObjectPull& pull,
                           const SpringParams& params = {});

}  // namespace fg::viewer
