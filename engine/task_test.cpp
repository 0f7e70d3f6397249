// Task behaviour without a simulation: errors, drop test, goal ranges, goal-relative state,
// the task list and the task-file loader.

#include "engine/task.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/asset_error.h"
#include "engine/assets.h"
#include "engine/json_reader.h"
#include "engine/task_config.h"
#include "engine/tasks/ball.h"
#include "engine/tasks/knob.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

KnobTask knob() { return KnobTask(load_task_config(kAssets + "/tasks/knob.json")); }
BallTask ball() { return BallTask(load_task_config(kAssets + "/tasks/ball.json")); }

Eigen::Quaterniond about(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

TEST(RotationAngleBetween, IsTheGeodesicAngle) {
  const Eigen::Quaterniond a = about(0.3, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(rotation_angle_between(a, a), 0, 1e-7);
  EXPECT_NEAR(rotation_angle_between(a, a * about(0.7, Eigen::Vector3d::UnitY())), 0.7, 1e-12);
  // q and -q are the same rotation.
  const Eigen::Quaterniond b = about(2.5, Eigen::Vector3d(0, 1, 1));
  const Eigen::Quaterniond minus_b(-b.w(), -b.x(), -b.y(), -b.z());
  EXPECT_NEAR(rotation_angle_between(Eigen::Quaterniond::Identity(), minus_b), 2.5, 1e-12);
  // Angles beyond pi come back as 2 pi - angle.
  EXPECT_NEAR(
      rotation_angle_between(Eigen::Quaterniond::Identity(), about(4.0, Eigen::Vector3d::UnitX())),
      2 * M_PI - 4.0, 1e-12);
}

TEST(Uniform01, IsInTheUnitIntervalAndReproducible) {
  std::mt19937_64 a(7), b(7);
  for (int i = 0; i < 1000; ++i) {
    const double x = uniform01(a);
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
    EXPECT_EQ(x, uniform01(b));
  }
}

TEST(KnobTask, ErrorIsTheAngleDifference) {
  const KnobTask t = knob();
  ObjectState s;
  s.angle = 0.4;
  Goal g;
  g.angle = 1.5;
  EXPECT_DOUBLE_EQ(t.error(s, g), 1.1);
  EXPECT_DOUBLE_EQ(t.rotation_error(s, g), 1.1);
  EXPECT_EQ(t.position_error(s, g), 0);
  // Unwrapped: a full turn is not the same dial position for the task.
  s.angle = 1.5 + 2 * M_PI;
  EXPECT_NEAR(t.error(s, g), 2 * M_PI, 1e-12);
  EXPECT_FALSE(t.dropped(s));
}

TEST(KnobTask, GoalRatioIsTheErrorOverTheTolerance) {
  const KnobTask t = knob();
  ObjectState s;
  s.angle = 0.3;
  Goal g;
  g.angle = 0.3 + 2 * t.settings().tolerance;
  EXPECT_NEAR(t.goal_ratio(s, g), 2.0, 1e-12);
}

TEST(KnobTask, GoalRange) {
  const KnobTask t = knob();
  EXPECT_EQ(t.name(), "knob");
  EXPECT_NEAR(t.default_goal().angle, M_PI / 2, 1e-12);
  EXPECT_NO_THROW(t.check_goal(t.default_goal()));
  Goal g;
  for (double bad : {4.0, -4.0, std::nan("")}) {
    g.angle = bad;
    EXPECT_THROW(t.check_goal(g), std::invalid_argument) << bad;
  }
  std::mt19937_64 rng(3);
  double lo = 10, hi = -10;
  for (int i = 0; i < 2000; ++i) {
    const Goal s = t.sample_goal(rng);
    EXPECT_NO_THROW(t.check_goal(s));
    lo = std::min(lo, s.angle);
    hi = std::max(hi, s.angle);
  }
  // Uniform over [-pi, pi]: both ends get close.
  EXPECT_LT(lo, -M_PI + 0.05);
  EXPECT_GT(hi, M_PI - 0.05);
}

TEST(KnobTask, PolicyFeatureIsTheAngleStillToTurn) {
  const KnobTask t = knob();
  ObjectState s;
  s.angle = 0.9;
  s.position = Eigen::Vector3d(1e-7, 0, 0);
  Goal g;
  g.angle = 0.2;
  const ObjectFeatures f = t.policy_features(s, g);
  EXPECT_DOUBLE_EQ(f.angle, 0.7);
  EXPECT_EQ(f.position, Eigen::Vector3d::Zero());
  EXPECT_EQ(f.rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

// The goal codec of each kind round-trips exactly, and a malformed field is named.
TEST(Task, GoalJsonRoundTripsByGoalKind) {
  const KnobTask k = knob();
  EXPECT_EQ(k.goal_kind(), GoalKind::kAngle);
  EXPECT_FALSE(k.can_drop());
  Goal dial;
  dial.angle = -1.2345678901234567;
  const nlohmann::json dial_json = k.goal_json(dial);
  EXPECT_EQ(dial_json, nlohmann::json({{"angle", dial.angle}}));
  EXPECT_EQ(k.goal_from_json(JsonReader(dial_json, "goals.jsonl:1")).angle, dial.angle);

  const BallTask b = ball();
  EXPECT_EQ(b.goal_kind(), GoalKind::kPose);
  EXPECT_TRUE(b.can_drop());
  Goal pose;
  pose.rotation = about(0.7, Eigen::Vector3d(1, -2, 0.5));
  pose.offset = Eigen::Vector3d(0.004, -0.002, 0.001);
  const Goal back = b.goal_from_json(JsonReader(b.goal_json(pose), "goals.jsonl:1"));
  EXPECT_EQ(back.rotation.coeffs(), pose.rotation.coeffs());
  EXPECT_EQ(back.offset, pose.offset);

  try {
    b.goal_from_json(
        JsonReader(nlohmann::json({{"quat", {0, 0, 0, 0}}, {"pos", {0, 0, 0}}}), "goals.jsonl:3"));
    FAIL() << "a zero quaternion was accepted";
  } catch (const AssetError& e) {
    EXPECT_NE(std::string(e.what()).find("quat"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("goals.jsonl:3"), std::string::npos) << e.what();
  }
}

TEST(BallTask, ErrorWeighsPositionAndRotation) {
  const BallTask t = ball();
  ObjectState s;
  s.position = Eigen::Vector3d(0.003, 0.004, 0);
  s.orientation = about(0.5, Eigen::Vector3d::UnitZ());
  Goal g;
  g.rotation = about(0.2, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(t.position_error(s, g), 0.005, 1e-15);
  EXPECT_NEAR(t.rotation_error(s, g), 0.3, 1e-12);
  EXPECT_NEAR(t.error(s, g), t.settings().position_scale * 0.005 + 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(t.settings().position_scale, 40.0);
}

// The hold test needs both parts within tolerance: a small rotation error does not buy a large
// position error, unlike in the weighted error.
TEST(BallTask, GoalRatioIsTheWorsePartOverItsTolerance) {
  const BallTask t = ball();
  const double rot = t.settings().goal.tolerance_rotation;
  const double pos = t.settings().goal.tolerance_position;
  ObjectState s;
  Goal g;
  s.orientation = about(0.5 * rot, Eigen::Vector3d::UnitY());
  s.position = Eigen::Vector3d(0, 0, 0.9 * pos);
  EXPECT_NEAR(t.goal_ratio(s, g), 0.9, 1e-9);
  s.position = Eigen::Vector3d(0, 0, 0.1 * pos);
  EXPECT_NEAR(t.goal_ratio(s, g), 0.5, 1e-9);
  s.orientation = Eigen::Quaterniond::Identity();
  s.position = Eigen::Vector3d(1.5 * pos, 0, 0);
  EXPECT_NEAR(t.goal_ratio(s, g), 1.5, 1e-9);
}

TEST(BallTask, DroppedBeyondTheDropDistance) {
  const BallTask t = ball();
  const double d = t.settings().drop_distance;
  ObjectState s;
  s.position = Eigen::Vector3d(0, 0, -0.999 * d);
  EXPECT_FALSE(t.dropped(s));
  s.position = Eigen::Vector3d(0, 1.001 * d, 0);
  EXPECT_TRUE(t.dropped(s));
  s.position = Eigen::Vector3d(std::nan(""), 0, 0);
  EXPECT_TRUE(t.dropped(s));
}

TEST(BallTask, GoalRange) {
  const BallTask t = ball();
  EXPECT_NO_THROW(t.check_goal(t.default_goal()));
  Goal g;
  // The whole sphere (a smaller range is refused beyond its edge: engine/tasks/ball_test.cpp).
  g.rotation = about(M_PI, Eigen::Vector3d::UnitX());
  EXPECT_NO_THROW(t.check_goal(g));
  g = Goal{};
  g.offset = Eigen::Vector3d(t.settings().goal.max_offset * 1.01, 0, 0);
  EXPECT_THROW(t.check_goal(g), std::invalid_argument);
  g.offset = Eigen::Vector3d(std::nan(""), 0, 0);
  EXPECT_THROW(t.check_goal(g), std::invalid_argument);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 1000; ++i) {
    const Goal s = t.sample_goal(rng);
    EXPECT_NO_THROW(t.check_goal(s));
    EXPECT_NEAR(s.rotation.norm(), 1, 1e-12);
  }
}

TEST(BallTask, PolicyFeaturesComposeWithTheGoal) {
  const BallTask t = ball();
  ObjectState s;
  s.position = Eigen::Vector3d(0.01, 0, 0);
  s.orientation = about(0.8, Eigen::Vector3d(1, 1, 0));
  Goal g;
  g.offset = Eigen::Vector3d(0.004, 0, 0);
  g.rotation = about(0.3, Eigen::Vector3d(0, 0, 1));
  const ObjectFeatures r = t.policy_features(s, g);
  EXPECT_TRUE(
      r.position.isApprox(t.settings().position_scale * Eigen::Vector3d(0.006, 0, 0), 1e-12));
  EXPECT_TRUE((r.rotation * g.rotation).isApprox(s.orientation, 1e-12));
  // The relative rotation's distance to identity is the task's rotation error.
  EXPECT_NEAR(rotation_angle_between(Eigen::Quaterniond::Identity(), r.rotation),
              t.rotation_error(s, g), 1e-9);
}

TEST(BallTask, RelativeRotationIsTheSameForTheSameRollFromAnyGoal) {
  // The same roll still to do (0.5 rad about x in the hand frame) towards two goals far apart.
  const BallTask t = ball();
  const Eigen::Quaterniond roll = about(0.5, Eigen::Vector3d(1, 0, 0));
  for (const Eigen::Quaterniond& goal_rotation :
       {Eigen::Quaterniond::Identity(), about(1.4, Eigen::Vector3d(0, 1, 1))}) {
    Goal g;
    g.rotation = goal_rotation;
    ObjectState s;
    s.orientation = roll.conjugate() * goal_rotation;
    const ObjectFeatures r = t.policy_features(s, g);
    EXPECT_TRUE(r.rotation.isApprox(roll.conjugate(), 1e-12) ||
                r.rotation.isApprox(Eigen::Quaterniond(-roll.conjugate().coeffs()), 1e-12));
  }
}

TEST(RegisteredTasks, KnobBallJarBox) {
  ASSERT_EQ(registered_tasks().size(), 4u);
  EXPECT_STREQ(registered_tasks()[0].name, "knob");
  EXPECT_STREQ(registered_tasks()[1].name, "ball");
  EXPECT_STREQ(registered_tasks()[2].name, "jar");
  EXPECT_STREQ(registered_tasks()[3].name, "box");
  EXPECT_EQ(registered_task_names(), "knob, ball, jar, box");
  for (const TaskEntry& e : registered_tasks()) {
    const auto task = e.make(load_task_config(kAssets + "/tasks/" + e.name + ".json"));
    EXPECT_EQ(task->name(), e.name);
    EXPECT_EQ(e.has_faces, task->face_count() > 0) << e.name;
  }
}

// The viewer finds a task's goal description by the kind of goal the task declares.
TEST(RegisteredTasks, DescribeTheirGoalByItsKind) {
  for (const TaskEntry& e : registered_tasks()) {
    const auto task = e.make(load_task_config(kAssets + "/tasks/" + e.name + ".json"));
    EXPECT_EQ(task->angle_goal() != nullptr, task->goal_kind() == GoalKind::kAngle) << e.name;
    EXPECT_EQ(task->pose_goal() != nullptr, task->goal_kind() == GoalKind::kPose) << e.name;
  }
}

TEST(TaskConfig, ShippedFilesLoad) {
  const TaskConfig k = load_task_config(kAssets + "/tasks/knob.json");
  ASSERT_NE(KnobTask(k).angle_goal(), nullptr);
  EXPECT_EQ(KnobTask(k).pose_goal(), nullptr);
  EXPECT_NEAR(KnobTask(k).angle_goal()->axis.norm(), 1, 1e-15);
  EXPECT_EQ(k.start_pose, "dial_grip");
  const TaskConfig b = load_task_config(kAssets + "/tasks/ball.json");
  EXPECT_NE(BallTask(b).pose_goal(), nullptr);
  EXPECT_EQ(BallTask(b).angle_goal(), nullptr);
  EXPECT_DOUBLE_EQ(BallTask(b).settings().drop_distance, 0.07);
  EXPECT_GT(BallTask(b).contact_resistance().rolling, 0);
  // A hinged dial has no rolling contact to soften.
  EXPECT_EQ(KnobTask(k).contact_resistance().rolling, 0);
  // ypr (0, 12, 0) degrees: the fingers (+x) point 12 degrees below the horizon.
  EXPECT_NEAR((b.hand_to_world.linear() * Eigen::Vector3d::UnitX()).z(), -std::sin(12 * M_PI / 180),
              1e-12);
}

// A task file whose object is the other task's shape is refused by the task, naming the field
// (it used to load and build a default hinged cylinder, or a sphere for the knob's pull).
TEST(TaskConfig, ATaskRefusesTheOtherShape) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("fg_shape_test_" + std::to_string(getpid()));
  fs::create_directories(dir / "tasks");
  for (const char* f : {"hand.json", "world.json", "poses.json"})
    fs::copy_file(fs::path(kAssets) / f, dir / f);
  const auto error_loading = [&](const std::string& from, const std::string& as) -> std::string {
    nlohmann::json d = JsonReader::parse_file(kAssets + "/tasks/" + from + ".json");
    d["task"] = as;
    std::ofstream((dir / "tasks" / (as + ".json")).string()) << d.dump();
    try {
      load_assets(dir.string(), as);
    } catch (const AssetError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_loading("knob", "ball"),
            (dir / "tasks" / "ball.json").string() +
                ": object.shape: expected \"free_sphere\" for task ball, got \"hinged_cylinder\"");
  EXPECT_EQ(error_loading("ball", "knob"),
            (dir / "tasks" / "knob.json").string() +
                ": object.shape: expected \"hinged_cylinder\" for task knob, got \"free_sphere\"");
  fs::remove_all(dir);
}

TEST(TaskConfig, BadFieldsNameFileAndField) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("fg_task_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "knob.json").string();
  auto error_after = [&](const std::function<void(nlohmann::json&)>& edit) -> std::string {
    nlohmann::json d = JsonReader::parse_file(kAssets + "/tasks/knob.json");
    edit(d);
    std::ofstream(file) << d.dump();
    try {
      KnobTask{load_task_config(file)};
    } catch (const AssetError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_after([](nlohmann::json& d) {
              d["object"]["hinge_axis"] = {0, 0, 0};
            }),
            file + ": object.hinge_axis: expected a non-zero vector");
  EXPECT_EQ(error_after([](nlohmann::json& d) { d["object"]["shape"] = "cube"; }),
            file + ": object.shape: expected \"hinged_cylinder\" for task knob, got \"cube\"");
  EXPECT_EQ(error_after([](nlohmann::json& d) { d["goal"]["angle_default"] = 4; }),
            file + ": goal.angle_default: expected a number in [-3.14159, 3.14159], got 4");
  EXPECT_EQ(error_after([](nlohmann::json& d) { d["object"]["mass"] = -1; }),
            file + ": object.mass: expected a number in [0.001, 10], got -1");
  EXPECT_EQ(error_after([](nlohmann::json& d) { d["grasp"]["friction_cone_edges"] = 2; }),
            file + ": grasp.friction_cone_edges: expected an integer in [3, 64], got 2");
  const std::string ball_file = (dir / "ball.json").string();
  nlohmann::json ball = JsonReader::parse_file(kAssets + "/tasks/ball.json");
  ball["object"]["rolling_resistance"] = 0.5;
  std::ofstream(ball_file) << ball.dump();
  try {
    BallTask{load_task_config(ball_file)};
    ADD_FAILURE() << "a 0.5 m rolling resistance loaded";
  } catch (const AssetError& e) {
    EXPECT_EQ(std::string(e.what()),
              ball_file + ": object.rolling_resistance: expected a number in [0, 0.05], got 0.5");
  }
  // Found with tests/fuzz (task): a default goal outside the goal range loaded, and every run
  // without a goal then failed on it.
  ball = JsonReader::parse_file(kAssets + "/tasks/ball.json");
  ball["goal"]["max_rotation"] = M_PI / 2;
  ball["goal"]["default_quat"] = {0, 1, 0, 0};
  std::ofstream(ball_file) << ball.dump();
  try {
    BallTask{load_task_config(ball_file)};
    ADD_FAILURE() << "a default goal rotated by pi loaded with max_rotation pi/2";
  } catch (const AssetError& e) {
    EXPECT_EQ(std::string(e.what()),
              ball_file +
                  ": goal.default_quat: expected a rotation within max_rotation (1.5708 rad), got "
                  "3.14159 rad");
  }
  ball = JsonReader::parse_file(kAssets + "/tasks/ball.json");
  ball["goal"]["default_pos"] = {0, 0.02, 0};
  std::ofstream(ball_file) << ball.dump();
  try {
    BallTask{load_task_config(ball_file)};
    ADD_FAILURE() << "a default offset of 2 cm loaded with max_offset 1 cm";
  } catch (const AssetError& e) {
    EXPECT_EQ(std::string(e.what()),
              ball_file +
                  ": goal.default_pos: expected an offset within max_offset (0.01 m), got "
                  "0.02 m");
  }
  ball = JsonReader::parse_file(kAssets + "/tasks/ball.json");
  ball["goal"]["max_rotation"] = M_PI / 2;
  ball["goal"]["default_quat"] = {0.7071, 0.7071, 0, 0};
  std::ofstream(ball_file) << ball.dump();
  EXPECT_NEAR(rotation_angle_between(Eigen::Quaterniond::Identity(),
                                     BallTask(load_task_config(ball_file)).default_goal().rotation),
              M_PI / 2, 1e-9);  // the edge of the range loads
  ball = JsonReader::parse_file(kAssets + "/tasks/ball.json");
  ball["controller"].erase("goal_tolerance_position");
  std::ofstream(ball_file) << ball.dump();
  try {
    BallTask{load_task_config(ball_file)};
    ADD_FAILURE() << "a ball task without a position tolerance loaded";
  } catch (const AssetError& e) {
    EXPECT_EQ(std::string(e.what()),
              ball_file + ": controller.goal_tolerance_position: missing required field");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fg
