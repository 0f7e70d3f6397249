#include "app/viewer/interaction/object_spring.h"

#include <algorithm>
#include <cmath>

namespace fg::viewer {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// Grab points on a hinged object nearer the hinge than this fraction of the radius count as this
// far out: the lever, and with it the force, stays bounded near the axis.
constexpr double kMinLeverFraction = 0.25;

// A hinged object's axis in the world (the cylinder's local z).
Vector3d hinge_axis(const Eigen::Isometry3d& pose) { return pose.linear().col(2); }

}  // namespace

PullObject pull_object(const Task& task) {
  PullObject o;
  o.radius = task.config().object_radius;
  o.mass = task.config().object_mass;
  if (const AngleGoalSpec* hinge = task.angle_goal()) {
    o.hinged = true;
    o.height = hinge->height;
    o.friction_torque = hinge->friction_torque;
  }
  if (const Eigen::Vector3d* size = task.box_size()) o.box_size = *size;
  return o;
}

std::optional<double> intersect_object(const Ray& ray, const PullObject& object,
                                       const Eigen::Isometry3d& pose) {
  if (object.hinged) return intersect_cylinder(ray, pose, object.radius, object.height / 2);
  if (object.box_size.minCoeff() > 0) return intersect_box(ray, pose, object.box_size / 2);
  return intersect_sphere(ray, pose.translation(), object.radius);
}

std::optional<ObjectPull> start_pull(const Ray& ray, const PullObject& object,
                                     const Eigen::Isometry3d& pose) {
  const std::optional<double> t = intersect_object(ray, object, pose);
  if (!t) return std::nullopt;
  ObjectPull p;
  const Vector3d at = ray.at(*t);
  p.local_point = pose.inverse() * at;
  // Facing the camera: the target stays under the cursor at the depth it was grabbed.
  p.plane_point = at;
  p.plane_normal = ray.direction;
  p.target = at;
  return p;
}

void move_pull(ObjectPull& pull, const Ray& ray) {
  if (const auto t = intersect_plane(ray, pull.plane_point, pull.plane_normal))
    pull.target = ray.at(*t);
}

Matrix3d point_mass(const PullObject& object, const Eigen::Isometry3d& pose,
                    const Vector3d& offset) {
  const double m = object.mass;
  const double r = object.radius;
  if (!object.hinged) {
    // A force f at offset o accelerates the point by f / m + (I^-1 (o x f)) x o, that is by
    // (1 / m - [o]x I^-1 [o]x) f, with the world inertia I of a solid sphere (ODE's
    // dMassSetSphereTotal: 2/5 m r^2 about every axis) or a solid box (dMassSetBoxTotal:
    // m (b^2 + c^2) / 12 about its local x, and so on).
    Matrix3d inertia = 0.4 * m * r * r * Matrix3d::Identity();
    const Vector3d s = object.box_size;
    if (s.minCoeff() > 0) {
      const Vector3d sq = s.cwiseProduct(s);
      const Vector3d body(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y());
      inertia = pose.linear() * (m / 12 * body).asDiagonal() * pose.linear().transpose();
    }
    Matrix3d cross;
    cross << 0, -offset.z(), offset.y(), offset.z(), 0, -offset.x(), -offset.y(), offset.x(), 0;
    const Matrix3d inverse = Matrix3d::Identity() / m - cross * inertia.inverse() * cross;
    return inverse.inverse();
  }
  // On the hinge only the tangent axis x offset moves: inertia over the lever squared along it,
  // nothing the other ways (the hinge takes those forces).
  const double inertia = 0.5 * m * r * r;  // solid cylinder about its axis
  const Vector3d lever = hinge_axis(pose).cross(offset);
  const double length = lever.norm();
  if (length < 1e-12) return Matrix3d::Zero();
  const Vector3d tangent = lever / length;
  const double arm = std::max(length, kMinLeverFraction * r);
  return inertia / (arm * arm) * tangent * tangent.transpose();
}

Vector3d pull_force(const ObjectPull& pull, const PullObject& object, const ObjectMotion& motion,
                    double dt, const SpringParams& params) {
  const Vector3d point = pull.grab_point(motion.pose);
  const Vector3d offset = point - motion.pose.translation();
  const Vector3d velocity = motion.linear_velocity + motion.angular_velocity.cross(offset);
  const Vector3d stretch = pull.target - point;
  const double omega = std::min(params.omega, params.max_omega_dt / dt);
  // F = M (omega^2 stretch - 2 zeta omega v): a unit-mass spring-damper for the grab point.
  Vector3d f = point_mass(object, motion.pose, offset) *
               (omega * omega * stretch - 2 * params.damping_ratio * omega * velocity);
  if (object.hinged && object.friction_torque > 0) {
    // The hinge friction's breakaway force along the tangent, towards the target. It never
    // exceeds the friction, so on its own it cannot move the dial.
    const Vector3d lever = hinge_axis(motion.pose).cross(offset);
    const double length = lever.norm();
    if (length > 1e-12) {
      const Vector3d tangent = lever / length;
      const double arm = std::max(length, kMinLeverFraction * object.radius);
      f += tangent * (object.friction_torque / arm) *
           std::tanh(stretch.dot(tangent) / params.friction_ramp);
    }
  }
  const double max_force = params.max_acceleration * object.mass;
  const double norm = f.norm();
  if (norm > max_force) f *= max_force / norm;
  return f;
}

Vector3d apply_pull(Simulation& sim, const ObjectPull& pull, const SpringParams& params) {
  const Matrix3d R = sim.hand_to_world().linear();
  const ObjectState s = sim.object_state();
  ObjectMotion motion;
  motion.pose = sim.object_pose();
  motion.linear_velocity = R * s.linear_velocity;
  motion.angular_velocity = R * s.angular_velocity;
  const Vector3d f = pull_force(pull, pull_object(sim.task()), motion, sim.dt(), params);
  // push_object takes an impulse over the step and the point, both in the hand frame.
  const Vector3d offset = pull.grab_point(motion.pose) - motion.pose.translation();
  sim.push_object(R.transpose() * f * sim.dt(), R.transpose() * offset);
  return f;
}

}  // namespace fg::viewer
