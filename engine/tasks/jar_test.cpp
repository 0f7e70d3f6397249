// The jar lid: the thread moves the lid along its axis by the pitch per turn (against the
// closed form), the friction rises toward the seat, and a bad thread field is named.

#include "engine/tasks/jar.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/asset_error.h"
#include "engine/assets.h"
#include "engine/episode.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

const JarTask& jar_of(const Assets& a) { return dynamic_cast<const JarTask&>(*a.task); }

// Turns the lid with a torque about its axis for `steps` steps (a tangential push at the rim),
// then lets the thread's friction stop it.
void turn(Simulation& sim, const JarTask& task, double torque, int steps) {
  const TaskConfig& c = task.config();
  const Eigen::Vector3d rim = c.object_radius * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d tangent = task.settings().axis.cross(rim).normalized();
  for (int i = 0; i < steps; ++i) {
    sim.push_object(tangent * (torque / c.object_radius) * sim.dt(), rim);
    ASSERT_EQ(sim.step(), StepStatus::kOk);
  }
  for (int i = 0; i < 30; ++i) ASSERT_EQ(sim.step(), StepStatus::kOk);
}

TEST(JarTask, TheLidTravelsThePitchPerTurn) {
  const Assets a = load_assets(kAssets, "jar");
  const JarTask& task = jar_of(a);
  const Eigen::Vector3d& axis = task.settings().axis;
  Episode episode(a, task.default_goal());
  Simulation& sim = episode.sim();
  // Fingers out of the way.
  sim.set_hand_pose(a.poses.get("open"));
  const double pitch = task.thread().pitch;
  // Loosen about 2 turns, tighten past the start, tighten more, loosen a little.
  for (const auto& [torque, steps] : {std::pair{0.04, 14}, {-0.04, 18}, {-0.04, 10}, {0.04, 8}}) {
    turn(sim, task, torque, steps);
    const ObjectState s = sim.object_state();
    ASSERT_GT(std::abs(s.angle), 0.5);
    // Closed form: travel = pitch * angle / (2 pi) along the hinge axis, nothing across it.
    const double along = s.position.dot(axis);
    EXPECT_NEAR(along, pitch * s.angle / (2 * M_PI), 2e-5) << "at angle " << s.angle;
    EXPECT_NEAR(task.travel(s.angle), pitch * s.angle / (2 * M_PI), 1e-15);
    EXPECT_LT((s.position - along * axis).norm(), 2e-5);
  }
}

TEST(JarTask, TheJarIsSceneryUnderTheLid) {
  const Assets a = load_assets(kAssets, "jar");
  const JarTask& task = jar_of(a);
  Episode episode(a, task.default_goal());
  const std::vector<SceneryCylinder> jars = episode.sim().scenery_cylinders();
  ASSERT_EQ(jars.size(), 1u);
  EXPECT_DOUBLE_EQ(jars[0].radius, task.thread().jar_radius);
  EXPECT_DOUBLE_EQ(jars[0].length, task.thread().jar_height);
  // Its axis is the lid's, and it lies on the far side of the lid from the palm.
  const Eigen::Isometry3d lid = episode.sim().object_pose();
  EXPECT_GT(std::abs(jars[0].pose.linear().col(2).dot(lid.linear().col(2))), 1 - 1e-12);
  const Eigen::Vector3d axis = episode.sim().hand_to_world().linear() * task.settings().axis;
  const double seat_gap = -task.travel(task.thread().seat_angle);
  EXPECT_GT(seat_gap, 0);
  EXPECT_NEAR((lid.translation() - jars[0].pose.translation()).dot(axis),
              task.settings().height / 2 + task.thread().jar_height / 2 + seat_gap, 1e-12);
  for (const char* other : {"knob", "ball"}) {
    const Assets b = load_assets(kAssets, other);
    EXPECT_TRUE(Episode(b, b.task->default_goal()).sim().scenery_cylinders().empty()) << other;
  }
}

// What is drawn under the jar is the jar's own stand: from the jar's end away from the lid
// straight down to the floor (not the knob's stand from the lid's face through the jar).
TEST(JarTask, TheJarStandsOnTheFloor) {
  const Assets a = load_assets(kAssets, "jar");
  Episode episode(a, a.task->default_goal());
  const Simulation& sim = episode.sim();
  const SceneryCylinder jar = sim.scenery_cylinders().at(0);
  const Eigen::Vector3d down =
      (jar.pose.translation() - sim.object_pose().translation()).normalized();
  ASSERT_LT(down.z(), -0.99);
  const Eigen::Vector3d bottom = jar.pose.translation() + down * jar.length / 2;
  const std::vector<SceneryCylinder> stand = sim.decoration_cylinders();
  ASSERT_EQ(stand.size(), 2u);
  const auto end = [](const SceneryCylinder& s, double side) {
    return s.pose * Eigen::Vector3d(0, 0, side * s.length / 2);
  };
  EXPECT_LT((end(stand[0], -1) - bottom).norm(), 1e-12);
  EXPECT_NEAR(end(stand[0], 1).z(), a.world.floor_height, 1e-12);
  EXPECT_LT(stand[0].radius, jar.radius);
  EXPECT_NEAR(end(stand[1], -1).z(), a.world.floor_height, 1e-12);
}

// Turned anywhere in its goal range, the lid stays above the jar, and it meets the jar's top at
// the seat: the gap between the lid's far face and the jar is travel(angle) - travel(seat).
TEST(JarTask, TheLidNeverSinksIntoTheJar) {
  const Assets a = load_assets(kAssets, "jar");
  const JarTask& task = jar_of(a);
  Episode episode(a, task.default_goal());
  const SceneryCylinder jar = episode.sim().scenery_cylinders().at(0);
  const Eigen::Vector3d axis = episode.sim().hand_to_world().linear() * task.settings().axis;
  const Eigen::Vector3d start = episode.sim().object_pose().translation();
  const Eigen::Vector3d jar_top = jar.pose.translation() + axis * task.thread().jar_height / 2;
  const auto gap = [&](double angle) {
    const Eigen::Vector3d face = start + axis * (task.travel(angle) - task.settings().height / 2);
    return (face - jar_top).dot(axis);
  };
  EXPECT_NEAR(gap(task.thread().seat_angle), 0, 1e-12);
  for (double angle = -4 * M_PI; angle <= 4 * M_PI; angle += 0.1) EXPECT_GT(gap(angle), 0) << angle;
}

TEST(JarTask, FrictionRisesTowardTheSeat) {
  const Assets a = load_assets(kAssets, "jar");
  const JarTask& task = jar_of(a);
  const JarThread& t = task.thread();
  const double base = task.settings().friction_torque;
  EXPECT_DOUBLE_EQ(task.friction_torque(t.seat_angle), base + t.seat_torque);
  EXPECT_DOUBLE_EQ(task.friction_torque(t.seat_angle - 1), base + t.seat_torque);
  EXPECT_NEAR(task.friction_torque(t.seat_angle + t.seat_width), base + t.seat_torque / M_E, 1e-12);
  double last = task.friction_torque(t.seat_angle);
  for (double angle = t.seat_angle; angle < task.settings().max; angle += 0.25) {
    const double f = task.friction_torque(angle);
    EXPECT_LE(f, last);
    last = f;
  }
  EXPECT_LT(task.friction_torque(0), base + 1e-6);
}

TEST(JarTask, GoalsSpanTwoTurnsEitherWay) {
  const Assets a = load_assets(kAssets, "jar");
  EXPECT_EQ(a.task->goal_kind(), GoalKind::kAngle);
  EXPECT_NEAR(a.task->angle_goal()->max, 4 * M_PI, 1e-9);
  EXPECT_NEAR(a.task->angle_goal()->min, -4 * M_PI, 1e-9);
  Goal g;
  g.angle = 4.5 * M_PI;
  EXPECT_THROW(a.task->check_goal(g), std::invalid_argument);
}

TEST(JarTask, ABadThreadFieldIsNamed) {
  TaskConfig c = load_task_config(kAssets + "/tasks/jar.json");
  c.document["thread"]["pitch"] = -0.003;
  try {
    JarTask task(c);
    FAIL() << "a negative pitch loaded";
  } catch (const AssetError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("jar.json"), std::string::npos) << what;
    EXPECT_NE(what.find("thread.pitch"), std::string::npos) << what;
  }
  c = load_task_config(kAssets + "/tasks/jar.json");
  c.document["thread"]["seat_angle"] = -1.0;  // inside the goal range
  EXPECT_THROW(JarTask{c}, AssetError);
}

}  // namespace
}  // namespace fg
