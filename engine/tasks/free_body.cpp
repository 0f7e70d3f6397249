#include "engine/tasks/free_body.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/json_reader.h"

namespace fg {

namespace {

// How far a goal may lie past its range and still be in it: the rounding of a goal that was
// written as text and read back (rad of rotation, m of offset).
constexpr double kGoalRotationSlack = 1e-9;
constexpr double kGoalOffsetSlack = 1e-12;
// How far a goal's offset may lie off the palm plane (m): the rounding of an in-plane offset
// written as text, or typed to a tenth of a millimetre.
constexpr double kPlaneSlack = 1e-4;
// Bisection steps of the inverse CDF of the rotation angle: 2^-60 of the range, below a double's
// resolution there.
constexpr int kAngleBisections = 60;

// The Haar (uniform) measure on SO(3) gives a rotation's angle the density (1 - cos t) / pi on
// [0, pi]: its CDF restricted to [0, max] is (t - sin t) / (max - sin max). The angle for the
// uniform number u, by bisection on that CDF (monotone), so it is the same on every libm.
double haar_angle(double u, double max_angle) {
  const double total = max_angle - std::sin(max_angle);
  if (!(total > 0)) return u * max_angle;
  double lo = 0, hi = max_angle;
  for (int i = 0; i < kAngleBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid - std::sin(mid) < u * total)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

FreeBodyTask::FreeBodyTask(TaskConfig config, const std::string& shape) : Task(std::move(config)) {
  require_shape(shape);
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
  const JsonReader normal = goal.at("palm_normal");
  const Eigen::Vector3d n = normal.vector3_in(-1, 1);
  if (n.norm() < kMinDirectionNorm) normal.fail("expected a non-zero direction x, y, z");
  range.palm_normal = n.normalized();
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
  const double off_plane = std::abs(range.palm_normal.dot(settings_.default_offset));
  if (off_plane > kPlaneSlack) {
    os << "expected an offset in the palm plane (goal.palm_normal), got one " << off_plane * 1e3
       << " mm off it";
    goal.at("default_pos").fail(os.str());
  }
}

double FreeBodyTask::error(const ObjectState& s, const Goal& g) const {
  return settings_.position_scale * position_error(s, g) + rotation_error(s, g);
}

double FreeBodyTask::rotation_error(const ObjectState& s, const Goal& g) const {
  return rotation_angle_between(g.rotation, s.orientation);
}

double FreeBodyTask::position_error(const ObjectState& s, const Goal& g) const {
  return (s.position - goal_position(g)).norm();
}

// Both parts must be within tolerance, as in the success test, so neither can be traded for the
// other the way the weighted error trades them.
double FreeBodyTask::goal_ratio(const ObjectState& s, const Goal& g) const {
  return std::max(rotation_error(s, g) / settings_.goal.tolerance_rotation,
                  position_error(s, g) / settings_.goal.tolerance_position);
}

bool FreeBodyTask::dropped(const ObjectState& s) const {
  return !(s.position.norm() <= settings_.drop_distance);
}

// Orientations uniform over SO(3) (the Haar measure) restricted to angles up to max_rotation:
// a uniform axis, the angle from its Haar density. Offsets uniform in the disc of radius
// max_offset in the palm plane, where the object's centre can be.
Goal FreeBodyTask::sample_goal(std::mt19937_64& rng) const {
  Goal g;
  const double z = 2 * uniform01(rng) - 1;
  const double phi = 2 * M_PI * uniform01(rng);
  const double rxy = std::sqrt(std::max(0.0, 1 - z * z));
  const Eigen::Vector3d axis(rxy * std::cos(phi), rxy * std::sin(phi), z);
  const double angle = haar_angle(uniform01(rng), settings_.goal.max_rotation);
  g.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
  const Eigen::Vector3d& n = settings_.goal.palm_normal;
  // Two unit directions spanning the plane.
  const Eigen::Vector3d u = n.unitOrthogonal();
  const Eigen::Vector3d v = n.cross(u);
  const double radius = settings_.goal.max_offset * std::sqrt(uniform01(rng));
  const double around = 2 * M_PI * uniform01(rng);
  g.offset = radius * (std::cos(around) * u + std::sin(around) * v);
  return g;
}

void FreeBodyTask::check_goal(const Goal& g) const {
  const double angle = rotation_angle_between(Eigen::Quaterniond::Identity(), g.rotation);
  std::ostringstream os;
  if (!g.rotation.coeffs().allFinite() || !g.offset.allFinite()) {
    os << name() << " goal has a non-finite component";
  } else if (angle > settings_.goal.max_rotation + kGoalRotationSlack) {
    os << name() << " goal rotation " << angle << " rad exceeds the task's max_rotation "
       << settings_.goal.max_rotation << " (" << config().source_file << ": goal)";
  } else if (g.offset.norm() > settings_.goal.max_offset + kGoalOffsetSlack) {
    os << name() << " goal offset " << g.offset.norm() << " m exceeds the task's max_offset "
       << settings_.goal.max_offset << " (" << config().source_file << ": goal)";
  } else if (std::abs(settings_.goal.palm_normal.dot(g.offset)) > kPlaneSlack) {
    const Eigen::Vector3d& n = settings_.goal.palm_normal;
    os << name() << " goal offset lies " << std::abs(n.dot(g.offset)) * 1e3
       << " mm off the palm plane, where the object cannot be: expected an offset x, y, z with "
       << n.x() << " x + " << n.y() << " y + " << n.z() << " z = 0 (" << config().source_file
       << ": goal.palm_normal)";
  } else {
    return;
  }
  throw std::invalid_argument(os.str());
}

std::vector<std::string> FreeBodyTask::asked_fields() const {
  return {"/goal/max_rotation",
          "/goal/max_offset",
          "/goal/palm_normal",
          "/goal/default_quat",
          "/goal/default_pos",
          "/controller/goal_tolerance_rotation",
          "/controller/goal_tolerance_position"};
}

Goal FreeBodyTask::default_goal() const {
  Goal g;
  g.rotation = settings_.default_rotation;
  g.offset = settings_.default_offset;
  return g;
}

// For the ball (a sphere is symmetric) what a cycle must still do is the rotation from the goal to
// the ball in the hand frame, theta thetabar^-1. The paper's thetabar^-1 theta is that rotation
// seen from the goal's body frame: its axis turns with the goal, so two states that need the same
// roll look up to 180 degrees apart to the k-NN once the ball has left its start orientation. Both
// have the same angle, the goal error. The box is given the same; what it adds, how it lies in the
// hand, the cycle library keys (Task::library_orientation).
ObjectFeatures FreeBodyTask::policy_features(const ObjectState& s, const Goal& g) const {
  ObjectFeatures f;
  f.rotation = (s.orientation * g.rotation.conjugate()).normalized();
  f.position = settings_.position_scale * (s.position - goal_position(g));
  return f;
}

}  // namespace fg
