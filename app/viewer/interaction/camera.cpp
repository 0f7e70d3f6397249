#include "app/viewer/interaction/camera.h"

#include <algorithm>
#include <cmath>

namespace fg::viewer {

namespace {

// Radians of orbit per pixel of mouse motion: a 400 px drag turns the view ~180°.
constexpr double kOrbitPerPixel = 0.008;
constexpr double kNear = 0.005;
constexpr double kFar = 20.0;

struct Basis {
  Eigen::Vector3d forward, right, up;
};

Basis basis(const OrbitCamera& c) {
  Basis b;
  b.forward = (c.target - c.eye()).normalized();
  b.right = b.forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  b.up = b.right.cross(b.forward);
  return b;
}

}  // namespace

Eigen::Vector3d OrbitCamera::eye() const {
  const Eigen::Vector3d offset(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                               std::sin(pitch));
  return target + distance * offset;
}

Eigen::Matrix4d OrbitCamera::view() const {
  const Basis b = basis(*this);
  const Eigen::Vector3d e = eye();
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = b.right.transpose();
  v.block<1, 3>(1, 0) = b.up.transpose();
  v.block<1, 3>(2, 0) = -b.forward.transpose();
  v(0, 3) = -b.right.dot(e);
  v(1, 3) = -b.up.dot(e);
  v(2, 3) = b.forward.dot(e);
  return v;
}

Eigen::Matrix4d OrbitCamera::projection(double aspect) const {
  const double f = 1.0 / std::tan(fovy / 2);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (kFar + kNear) / (kNear - kFar);
  p(2, 3) = 2 * kFar * kNear / (kNear - kFar);
  p(3, 2) = -1;
  return p;
}

void OrbitCamera::orbit(double dx_px, double dy_px) {
  yaw -= dx_px * kOrbitPerPixel;
  yaw = std::remainder(yaw, 2 * M_PI);
  // Stop short of the poles so the up vector stays defined.
  pitch = std::clamp(pitch + dy_px * kOrbitPerPixel, -1.5, 1.55);
}

void OrbitCamera::pan(double dx_px, double dy_px, double viewport_height) {
  const Basis b = basis(*this);
  const double m = metres_per_pixel(target, viewport_height);
  target += (-dx_px * b.right + dy_px * b.up) * m;
}

void OrbitCamera::zoom(double steps) {
  distance = std::clamp(distance * std::pow(0.9, steps), 0.03, 10.0);
}

Ray OrbitCamera::ray_through_pixel(double px, double py, double width, double height) const {
  const Basis b = basis(*this);
  const double t = std::tan(fovy / 2);
  const double x = (2 * px / width - 1) * t * width / height;
  const double y = (1 - 2 * py / height) * t;
  return Ray{eye(), (b.forward + x * b.right + y * b.up).normalized()};
}

std::optional<Eigen::Vector2d> OrbitCamera::project(const Eigen::Vector3d& p, double width,
                                                    double height) const {
  const Eigen::Vector4d clip = projection(width / height) * view() * p.homogeneous();
  if (clip.w() <= 1e-9) return std::nullopt;
  const double nx = clip.x() / clip.w();
  const double ny = clip.y() / clip.w();
  return Eigen::Vector2d((nx + 1) / 2 * width, (1 - ny) / 2 * height);
}

double OrbitCamera::metres_per_pixel(const Eigen::Vector3d& p, double viewport_height) const {
  const Basis b = basis(*this);
  const double depth = std::max(kNear, (p - eye()).dot(b.forward));
  return 2 * depth * std::tan(fovy / 2) / viewport_height;
}

std::optional<double> intersect_plane(const Ray& ray, const Eigen::Vector3d& point,
                                      const Eigen::Vector3d& normal) {
  const double denom = ray.direction.dot(normal);
  if (std::abs(denom) < 1e-9) return std::nullopt;
  const double t = (point - ray.origin).dot(normal) / denom;
  if (t < 0) return std::nullopt;
  return t;
}

std::optional<double> intersect_sphere(const Ray& ray, const Eigen::Vector3d& centre,
                                       double radius) {
  const Eigen::Vector3d oc = ray.origin - centre;
  const double b = oc.dot(ray.direction);
  const double c = oc.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  if (-b - s >= 0) return -b - s;
  if (-b + s >= 0) return 0.0;  // the eye is inside
  return std::nullopt;
}

RaySegmentApproach closest_approach(const Ray& ray, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b) {
  // Closest points of a ray and a segment (Ericson, Real-Time Collision Detection §5.1.9),
  // with the ray's parameter clamped to t >= 0 instead of [0, 1].
  const Eigen::Vector3d d2 = b - a;
  const Eigen::Vector3d r = ray.origin - a;
  const double e = d2.squaredNorm();
  const double c = ray.direction.dot(r);
  RaySegmentApproach out;
  if (e < 1e-18) {
    out.t = std::max(0.0, -c);
    out.s = 0;
  } else {
    const double bb = ray.direction.dot(d2);
    const double f = d2.dot(r);
    const double denom = e - bb * bb;
    double s = denom > 1e-12 ? std::clamp((bb * (-c) + f) / denom, 0.0, 1.0) : 0.0;
    // Clamp s, take the ray's closest t for it (clamped to t >= 0), then s again for that t.
    double t = std::max(0.0, bb * s - c);
    s = std::clamp((bb * t + f) / e, 0.0, 1.0);
    t = std::max(0.0, bb * s - c);
    out.t = t;
    out.s = s;
  }
  out.distance = (ray.at(out.t) - (a + out.s * d2)).norm();
  return out;
}

std::optional<double> intersect_capsule(const Ray& ray, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b, double radius) {
  // Treat the capsule locally as the sphere at the segment's closest point: exact for the
  // caps, a close underestimate of the entry depth on the sides, enough for picking.
  const RaySegmentApproach ap = closest_approach(ray, a, b);
  if (ap.distance > radius) return std::nullopt;
  return intersect_sphere(ray, a + ap.s * (b - a), radius);
}

std::optional<double> intersect_box(const Ray& ray, const Eigen::Isometry3d& pose,
                                    const Eigen::Vector3d& half) {
  const Eigen::Vector3d o = pose.inverse() * ray.origin;
  const Eigen::Vector3d d = pose.linear().transpose() * ray.direction;
  double t0 = 0, t1 = 1e30;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > half[i]) return std::nullopt;
      continue;
    }
    double a = (-half[i] - o[i]) / d[i];
    double b = (half[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

std::optional<double> intersect_cylinder(const Ray& ray, const Eigen::Isometry3d& pose,
                                         double radius, double half_height) {
  // In the cylinder's frame it is the overlap of the slab |z| <= half_height and the infinite
  // cylinder x^2 + y^2 <= radius^2: the ray is inside both between the later entry and the
  // earlier exit.
  const Eigen::Vector3d o = pose.inverse() * ray.origin;
  const Eigen::Vector3d d = pose.linear().transpose() * ray.direction;
  double t0 = 0, t1 = 1e30;
  if (std::abs(d.z()) < 1e-12) {
    if (std::abs(o.z()) > half_height) return std::nullopt;
  } else {
    double a = (-half_height - o.z()) / d.z();
    double b = (half_height - o.z()) / d.z();
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  const double qa = d.x() * d.x() + d.y() * d.y();
  const double qb = o.x() * d.x() + o.y() * d.y();
  const double qc = o.x() * o.x() + o.y() * o.y() - radius * radius;
  if (qa < 1e-18) {
    if (qc > 0) return std::nullopt;  // parallel to the axis, outside the side
  } else {
    const double disc = qb * qb - qa * qc;
    if (disc < 0) return std::nullopt;
    const double s = std::sqrt(disc);
    t0 = std::max(t0, (-qb - s) / qa);
    t1 = std::min(t1, (-qb + s) / qa);
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

double closest_on_line(const Ray& ray, const Eigen::Vector3d& p, const Eigen::Vector3d& dir) {
  // Minimise |p + u dir - (o + t d)|^2 over u and t (both directions unit).
  const Eigen::Vector3d w0 = p - ray.origin;
  const double b = dir.dot(ray.direction);
  const double denom = 1 - b * b;
  if (denom < 1e-9) return 0;  // parallel: every u is as close
  return (b * ray.direction.dot(w0) - dir.dot(w0)) / denom;
}

}  // namespace fg::viewer
