#include "engine/task.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fg {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double rotation_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // |w| of a^-1 b, so q and -q (the same rotation) give the same angle.
  const double w = std::abs((a.conjugate() * b).normalized().w());
  return 2.0 * std::acos(std::min(1.0, w));
}

nlohmann::json Task::goal_json(const Goal& g) const {
  if (goal_kind() == GoalKind::kAngle) return {{"angle", g.angle}};
  return {{"quat", {g.rotation.w(), g.rotation.x(), g.rotation.y(), g.rotation.z()}},
          {"pos", {g.offset.x(), g.offset.y(), g.offset.z()}}};
}

Goal Task::goal_from_json(const JsonReader& r) const {
  Goal g = default_goal();
  if (goal_kind() == GoalKind::kAngle) {
    g.angle = r.at("angle").number();
    return g;
  }
  const auto q = r.at("quat").numbers<4>();
  const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
  if (rotation.norm() < 1e-9) r.at("quat").fail("expected a non-zero quaternion");
  g.rotation = rotation.normalized();
  g.offset = r.at("pos").vector3();
  return g;
}

// ---- knob ----

GoalKind KnobTask::goal_kind() const { return GoalKind::kAngle; }

bool KnobTask::can_drop() const { return false; }

double KnobTask::error(const ObjectState& s, const Goal& g) const {
  return std::abs(g.angle - s.angle);
}

double KnobTask::rotation_error(const ObjectState& s, const Goal& g) const { return error(s, g); }

double KnobTask::position_error(const ObjectState&, const Goal&) const { return 0; }

double KnobTask::goal_ratio(const ObjectState& s, const Goal& g) const {
  return error(s, g) / config().goal_tolerance_rotation;
}

bool KnobTask::dropped(const ObjectState&) const { return false; }

Goal KnobTask::sample_goal(std::mt19937_64& rng) const {
  Goal g;
  g.angle = config().goal_angle_min +
            (config().goal_angle_max - config().goal_angle_min) * uniform01(rng);
  return g;
}

void KnobTask::check_goal(const Goal& g) const {
  if (!std::isfinite(g.angle) || g.angle < config().goal_angle_min ||
      g.angle > config().goal_angle_max) {
    std::ostringstream os;
    os << "knob goal angle " << g.angle << " rad is outside [" << config().goal_angle_min << ", "
       << config().goal_angle_max << "] (" << config().source_file << ": goal)";
    throw std::invalid_argument(os.str());
  }
}

Goal KnobTask::default_goal() const {
  Goal g;
  g.angle = config().goal_angle_default;
  return g;
}

ObjectState KnobTask::relative_to_goal(const ObjectState& s, const Goal& g) const {
  ObjectState r = s;
  r.angle = s.angle - g.angle;
  r.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(r.angle, config().hinge_axis));
  r.position.setZero();
  return r;
}

// ---- ball ----

GoalKind BallTask::goal_kind() const { return GoalKind::kPose; }

bool BallTask::can_drop() const { return true; }

double BallTask::error(const ObjectState& s, const Goal& g) const {
  return config().position_scale * position_error(s, g) + rotation_error(s, g);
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
  return std::max(rotation_error(s, g) / config().goal_tolerance_rotation,
                  position_error(s, g) / config().goal_tolerance_position);
}

bool BallTask::dropped(const ObjectState& s) const {
  return !(s.position.norm() <= config().drop_distance);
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
      Eigen::Quaterniond(Eigen::AngleAxisd(config().goal_max_rotation * uniform01(rng), axis));
  Eigen::Vector3d p;
  do {
    p = Eigen::Vector3d(2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1, 2 * uniform01(rng) - 1);
  } while (p.norm() > 1);
  g.offset = config().goal_max_offset * p;
  return g;
}

void BallTask::check_goal(const Goal& g) const {
  const double angle = rotation_angle_between(Eigen::Quaterniond::Identity(), g.rotation);
  std::ostringstream os;
  if (!g.rotation.coeffs().allFinite() || !g.offset.allFinite()) {
    os << "ball goal has a non-finite component";
  } else if (angle > config().goal_max_rotation + 1e-9) {
    os << "ball goal rotation " << angle << " rad exceeds the task's max_rotation "
       << config().goal_max_rotation << " (" << config().source_file << ": goal)";
  } else if (g.offset.norm() > config().goal_max_offset + 1e-12) {
    os << "ball goal offset " << g.offset.norm() << " m exceeds the task's max_offset "
       << config().goal_max_offset << " (" << config().source_file << ": goal)";
  } else {
    return;
  }
  throw std::invalid_argument(os.str());
}

Goal BallTask::default_goal() const {
  Goal g;
  g.rotation = config().goal_default_rotation;
  g.offset = config().goal_default_offset;
  return g;
}

// The sphere is symmetric, so what a cycle must still do is the rotation from the goal to the
// ball in the hand frame, theta thetabar^-1. The paper's thetabar^-1 theta is that rotation seen
// from the goal's body frame: its axis turns with the goal, so two states that need the same roll
// look up to 180 degrees apart to the k-NN once the ball has left its start orientation. Both have
// the same angle, the goal error.
ObjectState BallTask::relative_to_goal(const ObjectState& s, const Goal& g) const {
  ObjectState r = s;
  r.orientation = (s.orientation * g.rotation.conjugate()).normalized();
  r.position = s.position - g.offset;
  return r;
}

}  // namespace fg
