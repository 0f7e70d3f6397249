#pragma once
// What every task's object does in ODE to become one dynamic body: placed, given its mass and
// the speed cap, and carrying its collision geom. Shared by the free objects (ball.cpp, box.cpp)
// and the hinged cylinders (hinged_object.cpp).

#include <memory>

#include <ode/ode.h>

#include <Eigen/Geometry>

#include "engine/object_body.h"

namespace fg {

/// A new dynamic body in the context's world at `position` with world `rotation` and `mass`,
/// capped at the context's angular speed, with `geom` attached to it.
dBodyID create_rigid_body(const ObjectBuildContext& c, dGeomID geom, const dMass& mass,
                          const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation);

/// A free object (a ball, a box): `geom` with `mass` as one body at the context's hand frame's
/// orientation, at `position` in the hand frame; its start orientation is the hand's.
std::unique_ptr<ObjectBody> make_free_body(const ObjectBuildContext& c, dGeomID geom,
                                           const dMass& mass, const Eigen::Vector3d& position);

}  // namespace fg
