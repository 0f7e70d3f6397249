#include "engine/tasks/ball.h"

#include <ode/ode.h>

#include "engine/tasks/rigid_body.h"

namespace fg {

BallTask::BallTask(TaskConfig config) : FreeBodyTask(std::move(config), "free_sphere") {}

std::unique_ptr<ObjectBody> BallTask::build_object(const ObjectBuildContext& c) const {
  const TaskConfig& tc = config();
  dGeomID geom = dCreateSphere(c.space, tc.object_radius);
  dMass mass;
  dMassSetSphereTotal(&mass, tc.object_mass, tc.object_radius);
  return make_free_body(c, geom, mass, tc.object_position);
}

}  // namespace fg
