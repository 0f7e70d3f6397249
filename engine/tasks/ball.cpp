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

namespace {

class SphereBody : public ObjectBody {
 public:
  SphereBody(const ObjectBuildContext& c, const TaskConfig& config) {
    const Eigen::Isometry3d& H = c.hand_to_world;
    geom_ = dCreateSphere(c.space, config.object_radius);
    dMass mass;
    dMassSetSphereTotal(&mass, config.object_mass, config.object_radius);
    // The ball starts in the hand frame's orientation, so its identity is the hand's.
    start_rotation_ = H.linear();
    body_ = create_rigid_body(c, geom_, mass, H * config.object_position, start_rotation_);
  }
  ::dxBody* body() const override { return body_; }
  ::dxGeom* geom() const override { return geom_; }
  Eigen::Matrix3d start_rotation() const override { return start_rotation_; }

 private:
  dBodyID body_ = nullptr;
  dGeomID geom_ = nullptr;
  Eigen::Matrix3d start_rotation_;
};

}  // namespace

std::unique_ptr<ObjectBody> BallTask::build_object(const ObjectBuildContext& c) const {
  return std::make_unique<SphereBody>(c, config());
}

}  // namespace fg
