#include "app/viewer/interaction/camera.h"

#include <cmath>

#include <gtest/gtest.h>

namespace fg::viewer {
namespace {

constexpr double kW = 900, kH = 600;

OrbitCamera camera() {
  OrbitCamera c;
  c.target = Eigen::Vector3d(0.1, -0.05, 0.2);
  c.yaw = 0.7;
  c.pitch = 0.4;
  c.distance = 0.5;
  return c;
}

TEST(OrbitCamera, EyeSitsAtDistanceAndTargetProjectsToCentre) {
  const OrbitCamera c = camera();
  EXPECT_NEAR((c.eye() - c.target).norm(), 0.5, 1e-12);
  const Eigen::Vector4d v = c.view() * c.target.homogeneous();
  EXPECT_NEAR(v.x(), 0, 1e-12);
  EXPECT_NEAR(v.y(), 0, 1e-12);
  EXPECT_NEAR(v.z(), -0.5, 1e-12);
  const auto px = c.project(c.target, kW, kH);
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), kW / 2, 1e-9);
  EXPECT_NEAR(px->y(), kH / 2, 1e-9);
}

TEST(OrbitCamera, RayThroughPixelAndProjectAreInverse) {
  const OrbitCamera c = camera();
  for (const Eigen::Vector2d& px :
       {Eigen::Vector2d(10, 20), Eigen::Vector2d(450, 300), Eigen::Vector2d(880, 590)}) {
    const Ray r = c.ray_through_pixel(px.x(), px.y(), kW, kH);
    EXPECT_NEAR(r.direction.norm(), 1, 1e-12);
    const auto back = c.project(r.at(0.37), kW, kH);
    ASSERT_TRUE(back);
    EXPECT_NEAR(back->x(), px.x(), 1e-7);
    EXPECT_NEAR(back->y(), px.y(), 1e-7);
  }
  // Pixel y grows downwards: a point above the target appears above the centre.
  const auto above = c.project(c.target + Eigen::Vector3d(0, 0, 0.05), kW, kH);
  ASSERT_TRUE(above);
  EXPECT_LT(above->y(), kH / 2);
  EXPECT_FALSE(c.project(c.eye() - (c.target - c.eye()), kW, kH));  // behind the eye
}

TEST(OrbitCamera, OrbitKeepsDistanceAndTargetAndClampsPitch) {
  OrbitCamera c = camera();
  const Eigen::Vector3d target = c.target;
  c.orbit(100, 0);
  EXPECT_NEAR(c.yaw, 0.7 - 0.8, 1e-12);
  EXPECT_NEAR((c.eye() - c.target).norm(), 0.5, 1e-12);
  EXPECT_EQ(c.target, target);
  c.orbit(0, 1e6);
  EXPECT_LT(c.pitch, M_PI / 2);
  c.orbit(0, -1e6);
  EXPECT_GT(c.pitch, -M_PI / 2);
}

TEST(OrbitCamera, ZoomScalesDistanceAndClamps) {
  OrbitCamera c = camera();
  c.zoom(1);
  EXPECT_NEAR(c.distance, 0.45, 1e-12);
  c.zoom(-2);
  EXPECT_NEAR(c.distance, 0.5 / 0.9, 1e-12);
  c.zoom(1000);
  EXPECT_DOUBLE_EQ(c.distance, 0.03);
  c.zoom(-1000);
  EXPECT_DOUBLE_EQ(c.distance, 10.0);
}

TEST(OrbitCamera, PanMovesTheSceneWithTheCursor) {
  OrbitCamera c = camera();
  const Eigen::Vector3d old_target = c.target;
  c.pan(40, -25, kH);
  const auto px = c.project(old_target, kW, kH);
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), kW / 2 + 40, 1e-6);
  EXPECT_NEAR(px->y(), kH / 2 - 25, 1e-6);
}

TEST(OrbitCamera, MetresPerPixelMatchesProjection) {
  const OrbitCamera c = camera();
  const double m = c.metres_per_pixel(c.target, kH);
  const Eigen::Matrix4d v = c.view();
  const Eigen::Vector3d up = v.block<1, 3>(1, 0).transpose();
  const auto a = c.project(c.target, kW, kH), b = c.project(c.target + up * m * 10, kW, kH);
  EXPECT_NEAR(a->y() - b->y(), 10, 1e-6);
}

TEST(RayMath, Intersections) {
  const Ray r{Eigen::Vector3d(0, 0, 1), -Eigen::Vector3d::UnitZ()};
  EXPECT_NEAR(*intersect_plane(r, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), 1, 1e-12);
  EXPECT_FALSE(intersect_plane(r, Eigen::Vector3d(0, 0, 2), Eigen::Vector3d::UnitZ()));  // behind
  EXPECT_NEAR(*intersect_sphere(r, Eigen::Vector3d(0, 0, 0.2), 0.1), 0.7, 1e-12);
  EXPECT_FALSE(intersect_sphere(r, Eigen::Vector3d(0.2, 0, 0.2), 0.1));
  Eigen::Isometry3d box = Eigen::Isometry3d::Identity();
  box.translation() = Eigen::Vector3d(0, 0, 0.5);
  box.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(*intersect_box(r, box, Eigen::Vector3d(0.1, 0.1, 0.05)), 0.45, 1e-12);
  EXPECT_NEAR(*intersect_capsule(r, Eigen::Vector3d(-1, 0, 0.3), Eigen::Vector3d(1, 0, 0.3), 0.02),
              0.68, 1e-9);
  const RaySegmentApproach a =
      closest_approach(r, Eigen::Vector3d(0.05, -1, 0.4), Eigen::Vector3d(0.05, 1, 0.4));
  EXPECT_NEAR(a.distance, 0.05, 1e-12);
  EXPECT_NEAR(a.t, 0.6, 1e-12);
  EXPECT_NEAR(a.s, 0.5, 1e-12);
  EXPECT_NEAR(closest_on_line(r, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::UnitX()), -0.1,
              1e-12);
}

}  // namespace
}  // namespace fg::viewer
