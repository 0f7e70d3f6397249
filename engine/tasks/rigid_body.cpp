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

namespace {

class FreeBody : public ObjectBody {
 public:
  FreeBody(const ObjectBuildContext& c, dGeomID geom, const dMass& mass,
           const Eigen::Vector3d& position)
      : geom_(geom), start_rotation_(c.hand_to_world.linear()) {
    body_ = create_rigid_body(c, geom_, mass, c.hand_to_world * position, start_rotation_);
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

std::unique_ptr<ObjectBody> make_free_body(const ObjectBuildContext& c, dGeomID geom,
                                           const dMass& mass, const Eigen::Vector3d& position) {
  return std::make_unique<FreeBody>(c, geom, mass, position);
}

}  // namespace fg
