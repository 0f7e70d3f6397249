// Goal options as typed (engine/goal_text.cpp, used by run, optimize and view): parsed and
// checked against the task, one-line errors naming the option.
#include "engine/goal_text.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "engine/assets.h"

namespace fg {
namespace {

std::string error_of(const GoalText& a, const Task& t) {
  try {
    a.resolve(t);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(GoalText, GoalsForTheKnob) {
  const Assets knob = load_assets(FG_ASSETS_DIR, "knob");
  GoalText a;
  EXPECT_FALSE(a.given());
  EXPECT_EQ(a.implied_task(), "");
  EXPECT_EQ(a.resolve(*knob.task).angle, knob.task->default_goal().angle);
  a.angle = 0.7;
  EXPECT_TRUE(a.given());
  EXPECT_EQ(a.implied_task(), "knob");
  EXPECT_DOUBLE_EQ(a.resolve(*knob.task).angle, 0.7);
  a.angle = 99;
  EXPECT_NE(error_of(a, *knob.task).find("knob goal angle 99 rad is outside"), std::string::npos);
  a = GoalText{};
  a.quat = "1,0,0,0";
  EXPECT_NE(error_of(a, *knob.task).find("apply to tasks with a pose goal (ball, box)"),
            std::string::npos);
}

TEST(GoalText, GoalsForTheBall) {
  const Assets ball = load_assets(FG_ASSETS_DIR, "ball");
  GoalText a;
  a.pos = "0.002, -0.001, 0";
  EXPECT_EQ(a.implied_task(), "ball");
  // The part not given is the start's (like `run`), not the task's default rotation.
  Goal g = a.resolve(*ball.task);
  EXPECT_TRUE(g.offset.isApprox(Eigen::Vector3d(0.002, -0.001, 0)));
  EXPECT_TRUE(g.rotation.isApprox(Eigen::Quaterniond::Identity()));
  a.quat = "2,0,0,0";
  g = a.resolve(*ball.task);
  EXPECT_NEAR(g.rotation.norm(), 1, 1e-12);
  a.quat = "1,0,0";
  EXPECT_EQ(error_of(a, *ball.task), "--goal-quat: expected 4 comma-separated numbers, got 3");
  a.quat = "1,x,0,0";
  EXPECT_EQ(error_of(a, *ball.task), "--goal-quat: \"x\" is not a finite number");
  a.quat = "0,0,0,0";
  EXPECT_EQ(error_of(a, *ball.task), "--goal-quat: expected a non-zero quaternion");
  a.quat = "0,0,0,1";  // 180 degrees: the whole sphere is in range
  EXPECT_NEAR(a.resolve(*ball.task).rotation.w(), 0, 1e-15);
  a.quat.clear();
  a.pos = "0,0,0.002";  // off the palm plane, where the ball cannot be
  EXPECT_NE(error_of(a, *ball.task).find("2 mm off the palm plane"), std::string::npos);
  a.pos = "0.5,0,0";
  EXPECT_NE(error_of(a, *ball.task).find("exceeds the task's max_offset"), std::string::npos);
  a = GoalText{};
  a.angle = 1;
  EXPECT_NE(error_of(a, *ball.task).find("--goal applies to tasks with an angle goal (knob, jar)"),
            std::string::npos);
}

TEST(GoalText, GoalsThatNameAFace) {
  const Assets box = load_assets(FG_ASSETS_DIR, "box");
  const Assets ball = load_assets(FG_ASSETS_DIR, "ball");
  const Task& task = *box.task;
  GoalText a;
  a.face = 2;
  EXPECT_TRUE(a.given());
  EXPECT_EQ(a.implied_task(), "box");
  Goal g = a.resolve(task);
  EXPECT_TRUE(g.rotation.isApprox(task.face_goal(2).rotation));
  EXPECT_EQ(g.offset, Eigen::Vector3d::Zero());
  a.pos = "0.003,0,0";
  g = a.resolve(task);
  EXPECT_TRUE(g.rotation.isApprox(task.face_goal(2).rotation));
  EXPECT_EQ(g.offset, Eigen::Vector3d(0.003, 0, 0));
  a.face = 7;
  EXPECT_NE(error_of(a, task).find("--goal-face: box face 7: expected 1 to 6"), std::string::npos);
  a.face = 3;
  a.quat = "1,0,0,0";
  EXPECT_NE(error_of(a, task).find("give one"), std::string::npos);
  a.quat.clear();
  EXPECT_NE(error_of(a, *ball.task)
                .find("--goal-face applies to tasks whose object has numbered "
                      "faces (box); the ball has none"),
            std::string::npos);
}

}  // namespace

// The options' help is made from the registry, so a new task appears there without an edit.
TEST(GoalText, OptionHelpNamesEveryRegisteredTaskOfItsGoalKind) {
  const GoalOptionHelp help = goal_option_help();
  for (const TaskEntry& t : registered_tasks()) {
    const bool angle = t.goal_kind == GoalKind::kAngle;
    EXPECT_EQ(help.angle.find(t.name) != std::string::npos, angle) << t.name;
    EXPECT_EQ(help.quat.find(t.name) != std::string::npos, !angle) << t.name;
    EXPECT_EQ(help.pos.find(t.name) != std::string::npos, !angle) << t.name;
    EXPECT_EQ(help.face.find(t.name) != std::string::npos, t.has_faces) << t.name;
  }
}

}  // namespace fg
