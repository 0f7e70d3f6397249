#pragma once
// The per-simulation part of a task's object: the ODE bodies, geoms and joints a task builds
// into one Simulation's world, and the numbers it keeps beside them (its part of SimSnapshot).
// A Task is shared by every simulation of a run and holds no state; each Simulation owns one
// ObjectBody and calls it around every step.

#include <vector>

#include <Eigen/Geometry>

#include "engine/snapshot.h"

// ODE's opaque handle types (ode/common.h), so this header need not include ODE.
struct dxWorld;
struct dxSpace;
struct dxBody;
struct dxGeom;
struct dxJoint;

namespace fg {

/// Where a task builds its object.
struct ObjectBuildContext {
  ::dxWorld* world = nullptr;
  ::dxSpace* space = nullptr;
  /// Pose of the hand frame in the world.
  Eigen::Isometry3d hand_to_world = Eigen::Isometry3d::Identity();
  /// Angular speed cap for every body (simulation.cpp: ODE aborts when one overflows).
  double max_angular_speed = 0;
  /// Height of the floor plane (world z, m), for decoration that stands on it.
  double floor_height = 0;
};

/// A static cylinder in the world frame, for drawing: capped, along its local z.
struct SceneryCylinder {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double radius = 0;
  double length = 0;
};

/// An object built into one simulation's world.
class ObjectBody {
 public:
  virtual ~ObjectBody() = default;

  /// The body the hand manipulates (saved as the snapshot's last body).
  virtual ::dxBody* body() const = 0;
  /// Its collision geom.
  virtual ::dxGeom* geom() const = 0;
  /// Static geoms the fingers can touch and the object cannot (a jar under its lid).
  virtual std::vector<::dxGeom*> scenery() const { return {}; }
  /// Cylinders drawn with the object that the simulation does not have (a knob's stand).
  virtual std::vector<SceneryCylinder> decoration() const { return {}; }
  /// World rotation of the body at the start: object_state's identity orientation.
  virtual Eigen::Matrix3d start_rotation() const = 0;
  /// Called before every world step, after the hand's targets are applied.
  virtual void before_step(double /*dt*/) {}
  /// Called after every world step.
  virtual void after_step() {}
  /// The object's unwrapped angle about its axis (rad); 0 for an object without one.
  virtual double angle() const { return 0; }
  /// The object's own part of the snapshot.
  virtual ObjectSnapshot save() const { return {}; }
  /// Restores it; called after the bodies have been restored.
  virtual void restore(const ObjectSnapshot& /*s*/) {}
};

}  // namespace fg
