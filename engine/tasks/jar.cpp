#include "engine/tasks/jar.h"

#include <algorithm>
#include <cmath>

#include <ode/ode.h>

#include "engine/json_reader.h"
#include "engine/ode_math.h"

namespace fg {

namespace {

// The seat lies at least this far below the start (rad), so the jar's top is under the lid.
constexpr double kMinSeatDepth = 0.01;

// The lid's carrier moves it along the axis; the jar is a static cylinder under it.
class JarBody : public HingedCylinderBody {
 public:
  JarBody(const ObjectBuildContext& c, const JarTask& task)
      : HingedCylinderBody(c, task, make_carrier(c, task.config())),
        task_(task),
        start_(c.hand_to_world * task.config().object_position),
        axis_(c.hand_to_world.linear() * task.settings().axis) {
    carrier_ = dJointGetBody(hinge(), 1);
    const JarThread& t = task.thread();
    // The jar's top is where the thread brings the lid's far face (away from the palm along
    // -axis) at the seat, so the lid sits on the jar there and stays above it at every angle
    // it can turn to (jar.h).
    const double gap = -task.travel(t.seat_angle);
    const Eigen::Vector3d centre =
        start_ - axis_ * (task.settings().height / 2 + gap + t.jar_height / 2);
    jar_ = dCreateCylinder(c.space, t.jar_radius, t.jar_height);
    dGeomSetPosition(jar_, centre.x(), centre.y(), centre.z());
    dMatrix3 r;
    to_ode(start_rotation(), r);
    dGeomSetRotation(jar_, r);
    stand_ =
        stand_to_floor(centre - axis_ * (t.jar_height / 2), -axis_, t.jar_radius, c.floor_height);
    place_carrier(0);
  }

  std::vector<::dxGeom*> scenery() const override { return {jar_}; }
  std::vector<SceneryCylinder> decoration() const override { return stand_; }

  void before_step(double) override {
    place_carrier(angle_rate());
    set_friction_torque(task_.friction_torque(angle()));
  }

  void restore(const ObjectSnapshot& s) override {
    HingedCylinderBody::restore(s);
    place_carrier(0);
  }

 private:
  static ::dxBody* make_carrier(const ObjectBuildContext& c, const TaskConfig& config) {
    dBodyID carrier = dBodyCreate(c.world);
    dBodySetKinematic(carrier);
    const Eigen::Vector3d p = c.hand_to_world * config.object_position;
    dBodySetPosition(carrier, p.x(), p.y(), p.z());
    return carrier;
  }

  // The carrier sits where the thread puts the lid at its current angle and moves with the
  // lid's spin, so the hinge's axial rows see a consistent velocity.
  void place_carrier(double rate) {
    const Eigen::Vector3d p = start_ + axis_ * task_.travel(angle());
    const Eigen::Vector3d v = axis_ * (task_.thread().pitch * rate / (2 * M_PI));
    dBodySetPosition(carrier_, p.x(), p.y(), p.z());
    dBodySetLinearVel(carrier_, v.x(), v.y(), v.z());
  }

  const JarTask& task_;
  Eigen::Vector3d start_;
  Eigen::Vector3d axis_;
  dBodyID carrier_ = nullptr;
  dGeomID jar_ = nullptr;
  std::vector<SceneryCylinder> stand_;
};

}  // namespace

JarTask::JarTask(TaskConfig config) : AngleGoalTask(std::move(config)) {
  const JsonReader thread(this->config().document, this->config().source_file);
  const JsonReader t = thread.at("thread");
  thread_.pitch = t.at("pitch").number_in(1e-4, 0.02);
  const double min_goal = settings().min;
  // Below the goal range and below the start, so the jar's top lies under the lid (JarBody).
  thread_.seat_angle = t.at("seat_angle").number_in(-200, std::min(min_goal, -kMinSeatDepth));
  thread_.seat_torque = t.at("seat_torque").number_in(0, 10);
  thread_.seat_width = t.at("seat_width").number_in(0.01, 10);
  thread_.jar_radius = t.at("jar_radius").number_in(0.005, 0.2);
  thread_.jar_height = t.at("jar_height").number_in(0.005, 0.5);
  thread_.height_feature_scale = t.at("height_feature_scale").number_in(0, 1000);
}

std::unique_ptr<ObjectBody> JarTask::build_object(const ObjectBuildContext& c) const {
  return std::make_unique<JarBody>(c, *this);
}

ObjectFeatures JarTask::policy_features(const ObjectState& s, const Goal& g) const {
  ObjectFeatures f = AngleGoalTask::policy_features(s, g);
  f.position.z() = thread_.height_feature_scale * travel(s.angle);
  return f;
}

double JarTask::travel(double angle) const { return thread_.pitch * angle / (2 * M_PI); }

double JarTask::friction_torque(double angle) const {
  const double to_seat = std::max(0.0, angle - thread_.seat_angle);
  return settings().friction_torque + thread_.seat_torque * std::exp(-to_seat / thread_.seat_width);
}

}  // namespace fg
