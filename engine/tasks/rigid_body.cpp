#include "engine/tasks/rigid_body.h"

#include "engine/ode_math.h"

namespace fg {

dBodyID create_rigid_body(const ObjectBuildContext& c, dGeomID geom, const dMass& mass,
                          const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  dBodyID body = dBodyCreate(c.world);
  dBodySetPosition(body, position.x(), position.y(), position.z());
  dMatrix3 r;
  to_ode(rotation, r);
  dBodySetRotation(body, r);
  dBodySetMass(body, &mass);
  dBodySetMaxAngularSpeed(body, c.max_angular_speed);
  dGeomSetBody(geom, body);
  return body;
}

}  // namespace fg
