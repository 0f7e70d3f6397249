#include "engine/tasks/box.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <ode/ode.h>

#include "engine/json_reader.h"
#include "engine/tasks/rigid_body.h"

namespace fg {

namespace {

// How far object.radius may differ from half the box's diagonal (m): a tenth of a millimetre,
// the rounding of a radius written by hand.
constexpr double kRadiusSlack = 1e-4;

}  // namespace

Eigen::Vector3d box_face_normal(int face) {
  switch (face) {
    case 1:
      return Eigen::Vector3d::UnitZ();
    case 2:
      return Eigen::Vector3d::UnitX();
    case 3:
      return Eigen::Vector3d::UnitY();
    case 4:
      return -Eigen::Vector3d::UnitY();
    case 5:
      return -Eigen::Vector3d::UnitX();
    case 6:
      return -Eigen::Vector3d::UnitZ();
    default:
      throw std::invalid_argument("box face " + std::to_string(face) + ": expected 1 to 6");
  }
}

BoxTask::BoxTask(TaskConfig config) : FreeBodyTask(std::move(config), "free_box") {
  const TaskConfig& c = this->config();
  const JsonReader root(c.document, c.source_file);
  const JsonReader object = root.at("object");
  size_ = object.at("size").vector3_in(0.005, 0.3);
  const double half_diagonal = 0.5 * size_.norm();
  if (std::abs(c.object_radius - half_diagonal) > kRadiusSlack) {
    std::ostringstream os;
    os << "expected half the box's diagonal, " << half_diagonal << " m for object.size, got "
       << c.object_radius << " m";
    object.at("radius").fail(os.str());
  }
  const JsonReader view = root.at("goal").at("view_direction");
  const Eigen::Vector3d v = view.vector3_in(-1, 1);
  if (v.norm() < kMinDirectionNorm) view.fail("expected a non-zero direction x, y, z");
  view_direction_ = v.normalized();
}

Goal BoxTask::face_goal(int face) const {
  const Eigen::Vector3d normal = box_face_normal(face);
  Goal g;
  g.rotation = Eigen::Quaterniond::FromTwoVectors(normal, view_direction_);
  // FromTwoVectors picks its own axis for opposite vectors; a half-turn about the normal's
  // unitOrthogonal keeps the goal the same on every platform.
  if (normal.dot(view_direction_) < -1 + 1e-12)
    g.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, normal.unitOrthogonal()));
  g.offset.setZero();
  return g;
}

Eigen::Vector3d BoxTask::goal_position(const Goal& g) const {
  return box_goal_position(size_, settings().goal.palm_normal, g);
}

std::unique_ptr<ObjectBody> BoxTask::build_object(const ObjectBuildContext& c) const {
  const TaskConfig& tc = config();
  dGeomID geom = dCreateBox(c.space, size_.x(), size_.y(), size_.z());
  dMass mass;
  dMassSetBoxTotal(&mass, tc.object_mass, size_.x(), size_.y(), size_.z());
  return make_free_body(c, geom, mass, tc.object_position);
}

}  // namespace fg
