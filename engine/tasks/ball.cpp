#include "engine/tasks/ball.h"

#include <ode/ode.h>

#include "engine/tasks/rigid_body.h"

namespace fg {

BallTask::BallTask(TaskConfig config) : FreeBodyTask(std::move(config), "free_sphere") {}

// The sphere is symmetric, so what a cycle must still do is the rotation from the goal to the
// ball in the hand frame, theta thetabar^-1. The paper's thetabar^-1 theta is that rotation seen
// from the goal's body frame: its axis turns with the goal, so two states that need the same roll
// look up to 180 degrees apart to the k-NN once the ball has left its start orientation. Both have
// the same angle, the goal error.
ObjectFeatures BallTask::policy_features(const ObjectState& s, const Goal& g) const {
  ObjectFeatures f;
  f.rotation = (s.orientation * g.rotation.conjugate()).normalized();
  f.position = settings().position_scale * (s.position - g.offset);
  return f;
}

std::unique_ptr<ObjectBody> BallTask::build_object(const ObjectBuildContext& c) const {
  const TaskConfig& tc = config();
  dGeomID geom = dCreateSphere(c.space, tc.object_radius);
  dMass mass;
  dMassSetSphereTotal(&mass, tc.object_mass, tc.object_radius);
  return make_free_body(c, geom, mass, tc.object_position);
}

}  // namespace fg
