#include "app/viewer/session/scene.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "app/viewer/session/session.h"

namespace fg::viewer {
namespace {

int count(const std::vector<DrawItem>& items, Shape shape) {
  return static_cast<int>(std::count_if(items.begin(), items.end(),
                                        [&](const DrawItem& d) { return d.shape == shape; }));
}

TEST(Scene, KnobShowsHandDialAndGoalRing) {
  Session s(default_assets_dir(), "knob");
  for (int i = 0; i < 60; ++i) s.step();
  ViewToggles t;
  t.contacts = t.forces = false;
  const auto items = build_scene(s.episode(), s.gizmo(), t, GizmoState{});
  EXPECT_EQ(count(items, Shape::kCapsule), kNumSegments);
  EXPECT_EQ(count(items, Shape::kRoundedBox), 1);
  EXPECT_EQ(count(items, Shape::kFloor), 1);
  EXPECT_EQ(count(items, Shape::kTorus), 1);
  EXPECT_TRUE(std::any_of(items.begin(), items.end(),
                          [](const DrawItem& d) { return d.pattern == Pattern::kDial; }));
  // Contact points add one sphere per contact.
  t.contacts = true;
  const auto with = build_scene(s.episode(), s.gizmo(), t, GizmoState{});
  EXPECT_EQ(count(with, Shape::kSphere) - count(items, Shape::kSphere),
            static_cast<int>(s.episode().sim().contacts().size()));
  // The transparent hand is translucent.
  t.transparent_hand = true;
  const auto clear = build_scene(s.episode(), s.gizmo(), t, GizmoState{});
  for (const DrawItem& d : clear) {
    if (d.shape == Shape::kCapsule) {
      EXPECT_LT(d.color.w(), 1.0f);
    }
  }
}

// Two arrows: the ball's goal moves in the palm plane only.
TEST(Scene, BallShowsGhostBallWithThreeRingsAndTwoArrows) {
  Session s(default_assets_dir(), "ball");
  ViewToggles t;
  const auto items = build_scene(s.episode(), s.gizmo(), t, GizmoState{});
  EXPECT_EQ(count(items, Shape::kTorus), 3);
  EXPECT_GE(count(items, Shape::kCone), 2);
  const int balls = static_cast<int>(std::count_if(
      items.begin(), items.end(), [](const DrawItem& d) { return d.pattern == Pattern::kBall; }));
  EXPECT_EQ(balls, 1);
  // The ghost ball at the goal: a translucent sphere as large as the ball.
  const double r = s.assets().task->config().object_radius;
  EXPECT_TRUE(std::any_of(items.begin(), items.end(), [&](const DrawItem& d) {
    return d.shape == Shape::kSphere && d.color.w() < 1 &&
           d.model.col(0).head<3>().norm() > 0.9 * r;
  }));
  t.goal_gizmo = false;
  EXPECT_EQ(count(build_scene(s.episode(), s.gizmo(), t, GizmoState{}), Shape::kTorus), 0);
}

// The box and its ghost, each with its 21 pips (1 + 2 + ... + 6, as on a die), the goal's rings.
TEST(Scene, BoxShowsItsLabelsAndAGhostBoxWithThem) {
  Session s(default_assets_dir(), "box");
  ViewToggles t;
  const auto items = build_scene(s.episode(), s.gizmo(), t, GizmoState{});
  EXPECT_EQ(count(items, Shape::kTorus), 3);
  const Eigen::Vector3d half = *s.assets().task->box_size() / 2;
  std::vector<DrawItem> boxes;
  for (const DrawItem& d : items)
    if (d.shape == Shape::kRoundedBox && d.params.x() < 0.9 * half.x() * 2) boxes.push_back(d);
  // The palm is a rounded box too, far larger.
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_NEAR(boxes[0].params.x(), half.x(), 1e-6);
  EXPECT_NEAR(boxes[0].params.z(), half.z(), 1e-6);
  EXPECT_EQ(boxes[1].pattern, Pattern::kGhost);
  const Eigen::Vector3f centre = boxes[0].model.block<3, 1>(0, 3);
  const auto pips = std::count_if(items.begin(), items.end(), [&](const DrawItem& d) {
    const double from_centre = (d.model.block<3, 1>(0, 3) - centre).norm();
    return d.shape == Shape::kSphere && d.model.col(2).head<3>().norm() < 1e-3 &&
           from_centre < 1.05 * s.assets().task->config().object_radius;
  });
  // The box's and the ghost's: the goal is the default, near the box.
  EXPECT_EQ(pips, 42);
  t.goal_gizmo = false;
  EXPECT_EQ(count(build_scene(s.episode(), s.gizmo(), t, GizmoState{}), Shape::kTorus), 0);
}

// The scene's cylinders are the forearm, the dial of an angle goal, and what the task's object
// declares: its scenery (a jar) and its decoration (a stand), each drawn once where it is.
TEST(Scene, DrawsTheStandsAndSceneryTheTaskDeclares) {
  for (const TaskEntry& task : registered_tasks()) {
    Session s(default_assets_dir(), task.name);
    const Simulation& sim = s.episode().sim();
    ViewToggles t;
    t.goal_gizmo = t.contacts = t.forces = false;
    std::vector<DrawItem> declared;
    for (const auto& list : {sim.scenery_cylinders(), sim.decoration_cylinders()}) {
      for (const SceneryCylinder& c : list) {
        Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
        m.block<3, 3>(0, 0) =
            c.pose.linear() * Eigen::Vector3d(c.radius, c.radius, c.length).asDiagonal();
        m.block<3, 1>(0, 3) = c.pose.translation();
        DrawItem d;
        d.model = m.cast<float>();
        declared.push_back(d);
      }
    }
    std::vector<DrawItem> drawn;
    for (const DrawItem& d : build_scene(s.episode(), s.gizmo(), t, GizmoState{}))
      if (d.shape == Shape::kCylinder && d.pattern != Pattern::kDial) drawn.push_back(d);
    ASSERT_EQ(drawn.size(), declared.size() + 1) << task.name;  // and the forearm
    for (const DrawItem& want : declared) {
      EXPECT_EQ(
          std::count_if(drawn.begin(), drawn.end(),
                        [&](const DrawItem& d) { return d.model.isApprox(want.model, 1e-5f); }),
          1)
          << task.name;
    }
  }
}

TEST(Scene, PickSurfaceHitsThePalmFromAbove) {
  Session s(default_assets_dir(), "ball");
  const Simulation& sim = s.episode().sim();
  const Eigen::Vector3d palm = sim.hand_to_world() * Eigen::Vector3d(-0.036, 0, 0);
  const Ray down{palm + Eigen::Vector3d(0, 0, 0.5), -Eigen::Vector3d::UnitZ()};
  const auto p = pick_surface(s.episode(), down);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->z(), palm.z() + 0.012, 0.004);  // the palm's top face (tilted 12 degrees)
  // Missing everything but the floor lands on the floor.
  const Ray far{Eigen::Vector3d(1.5, 1.5, 0.5), -Eigen::Vector3d::UnitZ()};
  EXPECT_NEAR(pick_surface(s.episode(), far)->z(), 0, 1e-12);
}

TEST(Scene, DefaultCameraLooksAtTheHand) {
  for (const char* task : {"knob", "ball", "jar"}) {
    Session s(default_assets_dir(), task);
    const OrbitCamera c = default_camera(s.episode().sim());
    const auto px = c.project(s.episode().sim().hand_to_world().translation(), 800, 600);
    ASSERT_TRUE(px) << task;
    EXPECT_GT(px->x(), 100) << task;
    EXPECT_LT(px->x(), 700) << task;
    EXPECT_GT(px->y(), 50) << task;
    EXPECT_LT(px->y(), 550) << task;
  }
}

}  // namespace
}  // namespace fg::viewer
