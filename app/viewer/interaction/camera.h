#pragma once
// The orbit camera of the 3D view and the ray math used for picking. No GL here, so input
// mapping is unit-tested without a window. Pixel coordinates are window coordinates inside
// the 3D viewport, origin at its top-left, y down (what GLFW's cursor callback reports).

#include <optional>

#include <Eigen/Geometry>

namespace fg::viewer {

/// A half-line: origin plus t * direction for t >= 0; direction is unit length.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();

  /// The point at parameter t.
  Eigen::Vector3d at(double t) const { return origin + t * direction; }
};

/// Camera orbiting a target point; world +z is up (the floor is z = 0).
struct OrbitCamera {
  Eigen::Vector3d target = Eigen::Vector3d(0, 0, 0.2);
  /// Azimuth of the eye around the target, about world z (rad).
  double yaw = 0.0;
  /// Elevation of the eye above the target's horizontal plane (rad).
  double pitch = 0.4;
  /// Eye-to-target distance (m).
  double distance = 0.45;
  /// Vertical field of view (rad).
  double fovy = 0.7;

  /// Eye position in the world.
  Eigen::Vector3d eye() const;
  /// World-to-camera matrix (OpenGL convention: the camera looks down its -z).
  Eigen::Matrix4d view() const;
  /// Perspective projection for the given width/height ratio.
  Eigen::Matrix4d projection(double aspect) const;

  /// Rotates the eye around the target by a mouse motion in pixels (pitch stays within ±89°).
  void orbit(double dx_px, double dy_px);
  /// Moves the target in the view plane so the scene follows the cursor (viewport height in px).
  void pan(double dx_px, double dy_px, double viewport_height);
  /// Scales the distance by 0.9 per scroll step (positive = closer), kept in [0.03, 10] m.
  void zoom(double steps);

  /// Ray from the eye through pixel (px, py) of a width x height viewport.
  Ray ray_through_pixel(double px, double py, double width, double height) const;
  /// Pixel (px, py) where world point p appears; nullopt when p is behind the eye.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p, double width,
                                         double height) const;
  /// Size in metres of one pixel at the depth of world point p (for pick tolerances).
  double metres_per_pixel(const Eigen::Vector3d& p, double viewport_height) const;
};

/// Parameter t >= 0 where the ray meets the plane through `point` with normal `normal`.
std::optional<double> intersect_plane(const Ray& ray, const Eigen::Vector3d& point,
                                      const Eigen::Vector3d& normal);
/// Nearest t >= 0 where the ray enters the sphere.
std::optional<double> intersect_sphere(const Ray& ray, const Eigen::Vector3d& centre,
                                       double radius);
/// Nearest t >= 0 where the ray enters the capsule around segment a-b.
std::optional<double> intersect_capsule(const Ray& ray, const Eigen::Vector3d& a,
                                        const Eigen::Vector3d& b, double radius);
/// Nearest t >= 0 where the ray enters a box given by its pose and half extents.
std::optional<double> intersect_box(const Ray& ray, const Eigen::Isometry3d& pose,
                                    const Eigen::Vector3d& half);
/// Nearest t >= 0 where the ray enters a capped cylinder about its pose's local z, z in
/// [-half_height, half_height].
std::optional<double> intersect_cylinder(const Ray& ray, const Eigen::Isometry3d& pose,
                                         double radius, double half_height);

/// Closest approach between the ray and segment a-b: the ray parameter and the distance.
struct RaySegmentApproach {
  double t = 0;
  /// Parameter along the segment in [0, 1].
  double s = 0;
  double distance = 0;
};
/// Closest approach of the ray to segment a-b.
RaySegmentApproach closest_approach(const Ray& ray, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b);

/// Parameter u along the infinite line p + u * dir (dir unit) closest to the ray.
double closest_on_line(const Ray& ray, const Eigen::Vector3d& p, const Eigen::Vector3d& dir);

}  // namespace fg::viewer
