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

Eigen::Vector3d box_goal_position(const Eigen::Vector3d& size, const Eigen::Vector3d& palm_normal,
                                  const Goal& g) {
  const Eigen::Matrix3d r = g.rotation.normalized().toRotationMatrix();
  const double turned = 0.5 * size.dot((r.transpose() * palm_normal).cwiseAbs());
  const double unturned = 0.5 * size.dot(palm_normal.cwiseAbs());
  return g.offset + (turned - unturned) * palm_normal;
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
  // A face names the orientation; an offset may go with it.
  if (r.has("face")) {
    const JsonReader face = r.at("face");
    try {
      g = face_goal(static_cast<int>(face.integer_in(1, std::max(1, face_count()))));
    } catch (const std::invalid_argument& e) {
      face.fail(e.what());
    }
    if (r.has("quat")) r.at("quat").fail("expected either \"face\" or \"quat\", not both");
    if (r.has("pos")) g.offset = r.at("pos").vector3();
    return g;
  }
  const auto q = r.at("quat").numbers<4>();
  const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
  if (rotation.norm() < kMinDirectionNorm) r.at("quat").fail("expected a non-zero quaternion");
  g.rotation = rotation.normalized();
  g.offset = r.at("pos").vector3();
  return g;
}

Goal Task::face_goal(int face) const {
  throw std::invalid_argument("task " + name() + " has no faces to ask for (face " +
                              std::to_string(face) + ")");
}

void Task::require_shape(const std::string& shape) const {
  const JsonReader field =
      JsonReader(config_.document, config_.source_file).at("object").at("shape");
  const std::string got = field.string();
  if (got != shape)
    field.fail("expected \"" + shape + "\" for task " + config_.name + ", got \"" + got + "\"");
}

}  // namespace fg
