#include "engine/tasks/hinged_object.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <ode/ode.h>

#include "engine/asset_error.h"
#include "engine/ode_math.h"
#include "engine/tasks/rigid_body.h"

namespace fg {

namespace {

// The stand (stand_to_floor): drawn only under an object whose far side faces down within
// about 25 degrees and is higher than kStandMinHeight above the floor; its rod and foot plate
// are these fractions of the object's radius, the plate this thick (m).
constexpr double kStandMinDownCosine = 0.9;
constexpr double kStandMinHeight = 0.01;
constexpr double kStandRodRadius = 0.22;
constexpr double kStandFootRadius = 1.3;
constexpr double kStandFootThickness = 0.006;

// The cylinder of `radius` whose axis runs from a to b (local +z towards b).
SceneryCylinder cylinder_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 double radius) {
  const Eigen::Vector3d d = b - a;
  SceneryCylinder c;
  c.pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d.normalized())
                        .toRotationMatrix();
  c.pose.translation() = (a + b) / 2;
  c.radius = radius;
  c.length = d.norm();
  return c;
}

}  // namespace

std::vector<SceneryCylinder> stand_to_floor(const Eigen::Vector3d& base,
                                            const Eigen::Vector3d& down, double radius,
                                            double floor_height) {
  if (!(down.normalized().z() < -kStandMinDownCosine) ||
      !(base.z() > floor_height + kStandMinHeight))
    return {};
  const Eigen::Vector3d foot(base.x(), base.y(), floor_height);
  return {cylinder_between(base, foot, kStandRodRadius * radius),
          cylinder_between(foot, foot + Eigen::Vector3d(0, 0, kStandFootThickness),
                           kStandFootRadius * radius)};
}

AngleGoalTask::AngleGoalTask(TaskConfig config) : Task(std::move(config)) {
  if (this->config().object_kind != ObjectKind::kHingedCylinder)
    throw AssetError(this->config().source_file, "object.shape",
                     "expected \"hinged_cylinder\" for task " + this->config().name);
}

HingedCylinderBody::HingedCylinderBody(const ObjectBuildContext& c, const TaskConfig& config,
                                       ::dxBody* carrier) {
  const Eigen::Isometry3d& H = c.hand_to_world;
  const Eigen::Vector3d position = H * config.object_position;
  const Eigen::Vector3d axis = H.linear() * config.hinge_axis;
  // The cylinder's local z is the hinge axis.
  start_rotation_ =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  geom_ = dCreateCylinder(c.space, config.object_radius, config.object_height);
  dMass mass;
  dMassSetCylinderTotal(&mass, config.object_mass, kOdeAxisZ, config.object_radius,
                        config.object_height);
  body_ = create_rigid_body(c, geom_, mass, position, start_rotation_);
  hinge_ = dJointCreateHinge(c.world, nullptr);
  dJointAttach(hinge_, body_, carrier);
  dJointSetHingeAnchor(hinge_, position.x(), position.y(), position.z());
  dJointSetHingeAxis(hinge_, axis.x(), axis.y(), axis.z());
  // A velocity motor with zero target and bounded torque acts as dry hinge friction.
  dJointSetHingeParam(hinge_, dParamVel, 0);
  set_friction_torque(config.hinge_friction_torque);
}

void HingedCylinderBody::after_step() {
  const double raw = dJointGetHingeAngle(hinge_);
  angle_ += std::remainder(raw - raw_angle_, 2.0 * M_PI);
  raw_angle_ = raw;
}

void HingedCylinderBody::restore(const ObjectSnapshot& s) {
  angle_ = s[0];
  raw_angle_ = s[1];
}

double HingedCylinderBody::angle_rate() const { return dJointGetHingeAngleRate(hinge_); }

void HingedCylinderBody::set_friction_torque(double torque) {
  dJointSetHingeParam(hinge_, dParamFMax, torque);
}

double AngleGoalTask::error(const ObjectState& s, const Goal& g) const {
  return std::abs(g.angle - s.angle);
}

double AngleGoalTask::rotation_error(const ObjectState& s, const Goal& g) const {
  return error(s, g);
}

double AngleGoalTask::position_error(const ObjectState&, const Goal&) const { return 0; }

double AngleGoalTask::goal_ratio(const ObjectState& s, const Goal& g) const {
  return error(s, g) / config().goal_tolerance_rotation;
}

bool AngleGoalTask::dropped(const ObjectState&) const { return false; }

Goal AngleGoalTask::sample_goal(std::mt19937_64& rng) const {
  Goal g;
  g.angle = config().goal_angle_min +
            (config().goal_angle_max - config().goal_angle_min) * uniform01(rng);
  return g;
}

void AngleGoalTask::check_goal(const Goal& g) const {
  if (!std::isfinite(g.angle) || g.angle < config().goal_angle_min ||
      g.angle > config().goal_angle_max) {
    std::ostringstream os;
    os << name() << " goal angle " << g.angle << " rad is outside [" << config().goal_angle_min
       << ", " << config().goal_angle_max << "] (" << config().source_file << ": goal)";
    throw std::invalid_argument(os.str());
  }
}

Goal AngleGoalTask::default_goal() const {
  Goal g;
  g.angle = config().goal_angle_default;
  return g;
}

ObjectFeatures AngleGoalTask::policy_features(const ObjectState& s, const Goal& g) const {
  ObjectFeatures f;
  f.angle = s.angle - g.angle;
  return f;
}

}  // namespace fg
