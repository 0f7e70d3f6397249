#include "engine/tasks/ball.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <ode/ode.h>

#include "engine/json_reader.h"
#include "engine/tasks/rigid_body.h"

namespace fg {

namespace {

// How far a goal may lie past its range and still be in it: the rounding of a goal that was
// written as text and read back (rad of rotation, m of offset).
constexpr double kGoalRotationSlack = 1e-9;
constexpr double kGoalOffsetSlack = 1e-12;

}  // namespace

BallTask::BallTask(TaskConfig config) : Task(std::move(config)) {
  require_shape("free_sphere");
  const TaskConfig& c = this->config();
  const JsonReader root(c.document, c.source_file);
  const JsonReader object = root.at("object");
  settings_.contact.rolling = object.at("rolling_resistance").number_in(0, 0.05);
  settings_.contact.spinning = object.at("spinning_resistance").number_in(0, 0.05);
  const JsonReader goal = root.at("goal");
  PoseGoalSpec& range = settings_.goal;
  range.max_rotation = goal.at("max_rotation").number_in(0, M_PI);
  range.max_offset = goal.at("max_offset").number_in(0, 0.1);
  settings_.position_scale = goal.at("position_scale").number_in(0.1, 1000);
  const JsonReader controller = root.at("controller");
  range.tolerance_rotation = controller.at("goal_tolerance_rotation").number_in(1e-6, M_PI);
  range.tolerance_position = controller.at("goal_tolerance_position").number_in(1e-6, 0.1);
  settings_.drop_distance = object.at("drop_distance").number_in(0.005, 1);
  const JsonReader quat = goal.at("default_quat");
  quat.expect_array_size(4);
  std::array<double, 4> q{};
  for (size_t i = 0; i < 4; ++i) q[i] = quat.at(i).number_in(-1, 1);
  const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
  if (rotation.norm() < kMinDirectionNorm) quat.fail("expected a non-zero quaternion w, x, y, z");
  settings_.default_rotation = rotation.normalized();
  settings_.default_offset = goal.at("default_pos").vector3_in(-0.1, 0.1);
  // The default goal is a goal like any other: within the range, with check_goal's
  // tolerances, so a task that loads can always start on it.
  std::ostringstream os;
  const double angle =
      rotation_angle_between(Eigen::Quaterniond::Identity(), settings_.default_rotation);
  if (angle > range.max_rotation + kGoalRotationSlack) {
    os << "expected a rotation within max_rotation (" << range.max_rotation << " rad), got "
       << angle << " rad";
    quat.fail(os.str());
  }
  if (settings_.default_offset.norm() > range.max_offset + kGoalOffsetSlack) {
    os << "expected an offset within max_offset (" << range.max_offset << " m), got "
       << settings_.default_offset.norm() << " m";
    goal.at("default_pos").fail(os.str());
  }
}

double BallTask::error(const ObjectState& s, const Goal& g) const {
  return settings_.position_scale * position_error(s, g) + rotation_error(s, g);
}

double BallTask::rotation_error(const ObjectState& s, const Goal& g) const {
  return rotation_angle_between(g.rotation, s.orientation);
}

double BallTask::position_error(const ObjectState& s, const Goal& g) const {
  return (s.position - g.offset).norm();
}

// Both parts must be within tolerance, as in the success test, so neither can be traded for the
// other the way the weighted error trades them.
double BallTask::goal_ratio(const ObjectState& s, const Goal& g) const {
  return std::max(rotation_error(s, g) / settings_.goal.tolerance_rotation,
                  position_error(s, g) / settings_.goal.tolerance_position);
}

bool BallTask::dropped(const ObjectState& s) const {
  return !(s.position.norm() <= settings_.drop_distance);
}

Goal BallTask::sample_goal(std::mt19937_64& rng) const {
  Goal g;
  // Uniform axis on the sphere, angle uniform in [0, max]; offset uniform in the ball of radius
  // max.
  const double z = 2 * uniform01(rng) - 1;
  const double phi = 2 * M_PI * uniform01(rng);
  const double rxy = std::sqrt(std::max(0.0, 1 - z * z));
  const Eigen::Vector3d axis(rxy * std::cos(phi), rxy * std::sin(phi), z);
  g.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(settings_.goal.max_rotation * uniform01(rng), axis));
  Eigen::Vector3d p;
  do {
    p = Eigen::Vector3d(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1);
  } while (p.norm() > 1);
  g.offset = settings_.goal.max_offset * p;
  return g;
}

void BallTask::check_goal(const Goal& g) const {
  const double angle = rotation_angle_between(Eigen::Quaterniond::Identity(), g.rotation);
  std::ostringstream os;
  if (!g.rotation.coeffs().allFinite() || !g.offset.allFinite()) {
    os << "ball goal has a non-finite component";
  } else if (angle > settings_.goal.max_rotation + kGoalRotationSlack) {
    os << "ball goal rotation " << angle << " rad exceeds the task's max_rotation "
       << settings_.goal.max_rotation << " (" << config().source_file << ": goal)";
  } else if (g.offset.norm() > settings_.goal.max_offset + kGoalOffsetSlack) {
    os << "ball goal offset " << g.offset.norm() << " m exceeds the task's max_offset "
       << settings_.goal.max_offset << " (" << config().source_file << ": goal)";
  } else {
    return;
  }
  throw std::invalid_argument(os.str());
}

Goal BallTask::default_goal() const {
  Goal g;
  g.rotation = settings_.default_rotation;
  g.offset = settings_.default_offset;
  return g;
}

// The sphere is symmetric, so what a cycle must still do is the rotation from the goal to the
// ball in the hand frame, theta thetabar^-1. The paper's thetabar^-1 theta is that rotation seen
// from the goal's body frame: its axis turns with the goal, so two states that need the same roll
// look up to 180 degrees apart to the k-NN once the ball has left its start orientation. Both have
// the same angle, the goal error.
ObjectFeatures BallTask::policy_features(const ObjectState& s, const Goal& g) const {
  ObjectFeatures f;
  f.rotation = (s.orientation * g.rotation.conjugate()).normalized();
  f.position = settings_.position_scale * (s.position - g.offset);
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
