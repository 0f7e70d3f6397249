#include "engine/tasks/hinged_object.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <ode/ode.h>

#include "engine/json_reader.h"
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
  require_shape("hinged_cylinder");
  const JsonReader root(this->config().document, this->config().source_file);
  const JsonReader object = root.at("object");
  AngleGoalSpec& s = settings_;
  s.height = object.at("height").number_in(0.002, 0.3);
  const JsonReader axis = object.at("hinge_axis");
  s.axis = axis.vector3_in(-10, 10);
  if (s.axis.norm() < kMinDirectionNorm) axis.fail("expected a non-zero vector");
  s.axis.normalize();
  s.friction_torque = object.at("hinge_friction_torque").number_in(0, 10);
  const JsonReader goal = root.at("goal");
  s.min = goal.at("angle_min").number_in(-100, 100);
  s.max = goal.at("angle_max").number_in(-100, 100);
  if (!(s.min < s.max)) goal.at("angle_max").fail("expected angle_max > angle_min");
  s.default_angle = goal.at("angle_default").number_in(s.min, s.max);
  s.tolerance = root.at("controller").at("goal_tolerance").number_in(1e-6, M_PI);
}

HingedCylinderBody::HingedCylinderBody(const ObjectBuildContext& c, const AngleGoalTask& task,
                                       ::dxBody* carrier) {
  const TaskConfig& config = task.config();
  const AngleGoalSpec& hinge = task.settings();
  const Eigen::Isometry3d& H = c.hand_to_world;
  const Eigen::Vector3d position = H * config.object_position;
  const Eigen::Vector3d axis = H.linear() * hinge.axis;
  // The cylinder's local z is the hinge axis.
  start_rotation_ =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  geom_ = dCreateCylinder(c.space, config.object_radius, hinge.height);
  dMass mass;
  dMassSetCylinderTotal(&mass, config.object_mass, kOdeAxisZ, config.object_radius, hinge.height);
  body_ = create_rigid_body(c, geom_, mass, position, start_rotation_);
  hinge_ = dJointCreateHinge(c.world, nullptr);
  dJointAttach(hinge_, body_, carrier);
  dJointSetHingeAnchor(hinge_, position.x(), position.y(), position.z());
  dJointSetHingeAxis(hinge_, axis.x(), axis.y(), axis.z());
  // A velocity motor with zero target and bounded torque acts as dry hinge friction.
  dJointSetHingeParam(hinge_, dParamVel, 0);
  set_friction_torque(hinge.friction_torque);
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
  return error(s, g) / settings_.tolerance;
}

bool AngleGoalTask::dropped(const ObjectState&) const { return false; }

Goal AngleGoalTask::sample_goal(std::mt19937_64& rng) const {
  Goal g;
  g.angle = settings_.min + (settings_.max - settings_.min) * uniform01(rng);
  return g;
}

void AngleGoalTask::check_goal(const Goal& g) const {
  if (!std::isfinite(g.angle) || g.angle < settings_.min || g.angle > settings_.max) {
    std::ostringstream os;
    os << name() << " goal angle " << g.angle << " rad is outside [" << settings_.min << ", "
       << settings_.max << "] (" << config().source_file << ": goal)";
    throw std::invalid_argument(os.str());
  }
}

Goal AngleGoalTask::default_goal() const {
  Goal g;
  g.angle = settings_.default_angle;
  return g;
}

ObjectFeatures AngleGoalTask::policy_features(const ObjectState& s, const Goal& g) const {
  ObjectFeatures f;
  f.angle = s.angle - g.angle;
  return f;
}

}  // namespace fg
