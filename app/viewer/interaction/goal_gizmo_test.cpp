#include "app/viewer/interaction/goal_gizmo.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/assets.h"

namespace fg::viewer {
namespace {

constexpr double kW = 1000, kH = 700;
constexpr double kDeg = M_PI / 180;

GizmoFrame knob_frame() {
  GizmoFrame f;
  f.angle_goal = true;
  f.start_position = Eigen::Vector3d(0, 0, 0.2);
  f.angle_ring.centre = Eigen::Vector3d(0, 0, 0.19);
  f.angle_ring.axis = Eigen::Vector3d::UnitZ();
  f.angle_ring.zero_dir = Eigen::Vector3d::UnitX();
  f.angle_ring.radius = 0.045;
  return f;
}

OrbitCamera camera_above(const Eigen::Vector3d& target) {
  OrbitCamera c;
  c.target = target;
  c.yaw = 0.4;
  c.pitch = 1.1;  // looking down at the ring, not straight down
  c.distance = 0.35;
  return c;
}

Eigen::Vector2d pixel_of(const OrbitCamera& c, const Eigen::Vector3d& p) {
  return *c.project(p, kW, kH);
}
Ray ray_at(const OrbitCamera& c, const Eigen::Vector2d& px) {
  return c.ray_through_pixel(px.x(), px.y(), kW, kH);
}

TEST(KnobGizmo, RayThroughTheMarkerPixelHitsTheMarker) {
  const GoalGizmo g(knob_frame());
  const OrbitCamera cam = camera_above(Eigen::Vector3d(0, 0, 0.19));
  Goal goal;
  goal.angle = 1.0;
  const double mpp = cam.metres_per_pixel(g.frame().angle_ring.centre, kH);
  EXPECT_EQ(g.pick(ray_at(cam, pixel_of(cam, g.angle_marker(goal))), goal, mpp),
            GizmoHandle::kAngleMarker);
  // Elsewhere on the ring: the ring; far from it: nothing.
  EXPECT_EQ(g.pick(ray_at(cam, pixel_of(cam, g.frame().angle_ring.point_at(-2.0))), goal, mpp),
            GizmoHandle::kAngleRing);
  EXPECT_EQ(g.pick(ray_at(cam, Eigen::Vector2d(5, 5)), goal, mpp), GizmoHandle::kNone);
  EXPECT_EQ(g.pick(ray_at(cam, pixel_of(cam, g.frame().angle_ring.centre)), goal, mpp),
            GizmoHandle::kNone);
}

TEST(KnobGizmo, DraggingTheMarkerByThirtyDegreesTurnsTheGoalByThirty) {
  GoalGizmo g(knob_frame());
  const OrbitCamera cam = camera_above(Eigen::Vector3d(0, 0, 0.19));
  const double mpp = cam.metres_per_pixel(g.frame().angle_ring.centre, kH);
  Goal goal;
  goal.angle = 0.5;
  ASSERT_TRUE(g.begin_drag(ray_at(cam, pixel_of(cam, g.angle_marker(goal))), goal, mpp));
  EXPECT_EQ(g.active(), GizmoHandle::kAngleMarker);
  // Move in steps, like a mouse does, to +30 degrees.
  Goal now = goal;
  for (int k = 1; k <= 10; ++k) {
    now =
        g.drag_to(ray_at(cam, pixel_of(cam, g.frame().angle_ring.point_at(0.5 + 3.0 * k * kDeg))));
  }
  EXPECT_NEAR(now.angle, 0.5 + 30 * kDeg, 1e-6);
  // And back by 50 degrees.
  now = g.drag_to(ray_at(cam, pixel_of(cam, g.frame().angle_ring.point_at(0.5 - 20 * kDeg))));
  EXPECT_NEAR(now.angle, 0.5 - 20 * kDeg, 1e-6);
  g.end_drag();
  EXPECT_EQ(g.active(), GizmoHandle::kNone);
}

TEST(KnobGizmo, DragPastTheRangeIsClampedAndUnwrapsAcrossPi) {
  GoalGizmo g(knob_frame());
  const OrbitCamera cam = camera_above(Eigen::Vector3d(0, 0, 0.19));
  const double mpp = cam.metres_per_pixel(g.frame().angle_ring.centre, kH);
  Goal goal;
  goal.angle = 170 * kDeg;
  ASSERT_TRUE(g.begin_drag(ray_at(cam, pixel_of(cam, g.angle_marker(goal))), goal, mpp));
  Goal now = goal;
  for (int k = 1; k <= 8; ++k)
    now =
        g.drag_to(ray_at(cam, pixel_of(cam, g.frame().angle_ring.point_at((170 + 5 * k) * kDeg))));
  EXPECT_DOUBLE_EQ(now.angle, M_PI);  // clamped at the task's maximum, not wrapped to -pi
  now = g.drag_to(ray_at(cam, pixel_of(cam, g.frame().angle_ring.point_at(160 * kDeg))));
  EXPECT_NEAR(now.angle, 160 * kDeg, 1e-6);
}

TEST(KnobGizmo, ClickOnTheRingMovesTheGoalThere) {
  GoalGizmo g(knob_frame());
  const OrbitCamera cam = camera_above(Eigen::Vector3d(0, 0, 0.19));
  const double mpp = cam.metres_per_pixel(g.frame().angle_ring.centre, kH);
  Goal goal;
  goal.angle = 0;
  const Ray r = ray_at(cam, pixel_of(cam, g.frame().angle_ring.point_at(-100 * kDeg)));
  ASSERT_TRUE(g.begin_drag(r, goal, mpp));
  EXPECT_EQ(g.active(), GizmoHandle::kAngleRing);
  EXPECT_NEAR(g.drag_to(r).angle, -100 * kDeg, 1e-6);
}

TEST(KnobGizmo, RingAngleOfTheDialMatchesTheHingeAngle) {
  // The ring's angle convention must be the simulation's: turn the dial by a known angle via a
  // snapshot, step once, and compare where its local +x points with object_state().angle.
  const Assets assets = load_assets(default_assets_dir(), "knob");
  Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  const GizmoFrame f = gizmo_frame(sim);
  SimSnapshot s = sim.save();
  BodyState& b = s.bodies[kNumSegments];
  const Eigen::Quaterniond q0(b.quaternion[0], b.quaternion[1], b.quaternion[2], b.quaternion[3]);
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.6, f.angle_ring.axis) * q0;
  b.quaternion = {q.w(), q.x(), q.y(), q.z()};
  sim.restore(s);
  sim.step();
  const double angle = sim.object_state().angle;
  EXPECT_NEAR(angle, 0.6, 0.05);
  const Eigen::Vector3d pointer = f.angle_ring.centre + sim.object_pose().linear().col(0);
  EXPECT_NEAR(f.angle_ring.angle_of(pointer), angle, 1e-6);
}

GizmoFrame ball_frame() {
  GizmoFrame f;
  f.angle_goal = false;
  f.start_position = Eigen::Vector3d(0, 0, 0.3);
  f.object_radius = 0.033;
  f.max_rotation = M_PI / 2;
  f.max_offset = 0.01;
  return f;
}

TEST(BallGizmo, ArrowDragMovesTheOffsetAlongItsAxisAndClamps) {
  GoalGizmo g(ball_frame());
  const OrbitCamera cam = camera_above(Eigen::Vector3d(0, 0, 0.3));
  const double mpp = cam.metres_per_pixel(Eigen::Vector3d(0, 0, 0.3), kH);
  const Goal goal;
  const auto arrow = g.move_arrow(0, goal);
  const Eigen::Vector3d mid = (arrow[0] + arrow[1]) / 2;
  ASSERT_TRUE(g.begin_drag(ray_at(cam, pixel_of(cam, mid)), goal, mpp));
  EXPECT_EQ(g.active(), GizmoHandle::kMove0);
  Goal now = g.drag_to(ray_at(cam, pixel_of(cam, mid + Eigen::Vector3d(0.004, 0, 0))));
  EXPECT_NEAR(now.offset.x(), 0.004, 1e-6);
  EXPECT_NEAR(now.offset.y(), 0, 1e-12);
  now = g.drag_to(ray_at(cam, pixel_of(cam, mid + Eigen::Vector3d(0.03, 0, 0))));
  EXPECT_NEAR(now.offset.norm(), 0.01, 1e-12);  // max_offset
  EXPECT_EQ(g.ghost_pose(now).translation(), Eigen::Vector3d(0.01, 0, 0.3));
}

TEST(BallGizmo, RingDragRotatesTheGoalAboutItsAxis) {
  GoalGizmo g(ball_frame());
  const OrbitCamera cam = camera_above(Eigen::Vector3d(0, 0, 0.3));
  const double mpp = cam.metres_per_pixel(Eigen::Vector3d(0, 0, 0.3), kH);
  const Goal goal;
  const Ring ring = g.rotation_ring(2, goal);  // about hand z, seen from above
  ASSERT_TRUE(g.begin_drag(ray_at(cam, pixel_of(cam, ring.point_at(45 * kDeg))), goal, mpp));
  EXPECT_EQ(g.active(), GizmoHandle::kRotate2);
  const Goal now = g.drag_to(ray_at(cam, pixel_of(cam, ring.point_at(65 * kDeg))));
  const Eigen::AngleAxisd aa(now.rotation);
  EXPECT_NEAR(aa.angle(), 20 * kDeg, 1e-6);
  EXPECT_NEAR(aa.axis().z(), 1, 1e-6);
  // The ghost ball turned the same way in the world.
  const Eigen::Vector3d x = g.ghost_pose(now).linear().col(0);
  EXPECT_NEAR(std::atan2(x.y(), x.x()), 20 * kDeg, 1e-6);
}

TEST(BallGizmo, ClampKeepsGoalsInTheTaskRange) {
  const GizmoFrame f = ball_frame();
  Goal g;
  g.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 1, 0).normalized()));
  g.offset = Eigen::Vector3d(0.02, 0, 0);
  const Goal c = clamp_pose_goal(f, g);
  EXPECT_NEAR(Eigen::AngleAxisd(c.rotation).angle(), M_PI / 2, 1e-12);
  EXPECT_NEAR(c.offset.norm(), 0.01, 1e-15);
  // The real task accepts clamped goals.
  const Assets assets = load_assets(default_assets_dir(), "ball");
  Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  EXPECT_NO_THROW(assets.task->check_goal(clamp_pose_goal(gizmo_frame(sim), g)));
}

// The ball rests on the palm: a dragged goal stays in the palm plane, and the hand axis along
// the palm normal has no move arrow.
TEST(BallGizmo, GoalsStayInThePalmPlane) {
  const Assets assets = load_assets(default_assets_dir(), "ball");
  Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  const GizmoFrame f = gizmo_frame(sim);
  const Eigen::Vector3d n = assets.task->pose_goal()->palm_normal;
  EXPECT_NEAR((f.palm_normal - n).norm(), 0, 1e-15);
  Goal g;
  g.offset = Eigen::Vector3d(0.003, -0.002, 0.004);
  const Goal c = clamp_pose_goal(f, g);
  EXPECT_NEAR(n.dot(c.offset), 0, 1e-15);
  EXPECT_NO_THROW(assets.task->check_goal(c));
  const GoalGizmo gizmo(f);
  int arrows = 0;
  for (int i = 0; i < 3; ++i) arrows += gizmo.has_move_arrow(i) ? 1 : 0;
  EXPECT_EQ(arrows, 2);
}

// The ghost box stands where the task asks for the box's centre: on its 4 x 3 face (face 3 up)
// a centimetre above the start's centre along the palm normal, as the task's goal_position says.
TEST(BoxGizmo, TheGhostStandsWhereTheBoxWouldRest) {
  const Assets assets = load_assets(default_assets_dir(), "box");
  Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  const GoalGizmo gizmo(gizmo_frame(sim));
  const Eigen::Isometry3d hand = sim.hand_to_world();
  for (int face = 1; face <= 6; ++face) {
    Goal g = assets.task->face_goal(face);
    g.offset = Eigen::Vector3d(0.003, -0.002, 0);
    const Eigen::Vector3d want =
        gizmo.frame().start_position + hand.linear() * assets.task->goal_position(g);
    EXPECT_LT((gizmo.ghost_pose(g).translation() - want).norm(), 1e-12) << face;
  }
  const Goal up = assets.task->face_goal(3);
  const Eigen::Vector3d rise = hand.linear().transpose() *
                               (gizmo.ghost_pose(up).translation() - gizmo.frame().start_position);
  EXPECT_NEAR(rise.z(), 0.01, 1e-12);
}

}  // namespace
}  // namespace fg::viewer
