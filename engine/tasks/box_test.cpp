// The box (engine/tasks/box.cpp): its inertia against the closed form, its rest on the palm, the
// goals that show a face, and the checks of its file.

#include "engine/tasks/box.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include <unistd.h>

#include <gtest/gtest.h>
#include <ode/ode.h>

#include "engine/asset_error.h"
#include "engine/assets.h"
#include "engine/ode_runtime.h"
#include "engine/simulation.h"
#include "engine/task_config.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

BoxTask shipped_box() { return BoxTask(load_task_config(kAssets + "/tasks/box.json")); }

// The error of loading the shipped box file with `edit` applied, from a temporary copy.
std::string error_of_box_with(const std::function<void(nlohmann::json&)>& edit) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("fg_box_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  nlohmann::json doc = JsonReader::parse_file(kAssets + "/tasks/box.json");
  edit(doc);
  const std::string file = (dir / "box.json").string();
  std::ofstream(file) << doc.dump();
  std::string error;
  try {
    BoxTask task(load_task_config(file));
  } catch (const AssetError& e) {
    error = e.what();
  }
  std::filesystem::remove_all(dir);
  return error;
}

// A solid box's inertia about its centre is m (b^2 + c^2) / 12 about the axis along a, and so on.
TEST(BoxTask, InertiaIsThatOfASolidBox) {
  const BoxTask task = shipped_box();
  ensure_ode_initialized();
  ensure_ode_thread_data();
  dWorldID world = dWorldCreate();
  dSpaceID space = dHashSpaceCreate(nullptr);
  ObjectBuildContext c;
  c.world = world;
  c.space = space;
  c.max_angular_speed = 100;
  const std::unique_ptr<ObjectBody> body = task.build_object(c);
  dMass mass;
  dBodyGetMass(body->body(), &mass);
  const Eigen::Vector3d s = task.size();
  const double m = task.config().object_mass;
  EXPECT_DOUBLE_EQ(mass.mass, m);
  EXPECT_NEAR(mass.I[0], m * (s.y() * s.y() + s.z() * s.z()) / 12, 1e-15);
  EXPECT_NEAR(mass.I[5], m * (s.x() * s.x() + s.z() * s.z()) / 12, 1e-15);
  EXPECT_NEAR(mass.I[10], m * (s.x() * s.x() + s.y() * s.y()) / 12, 1e-15);
  EXPECT_EQ(mass.I[1], 0);
  EXPECT_EQ(mass.I[2], 0);
  EXPECT_EQ(mass.I[6], 0);
  dGeomDestroy(body->geom());
  dSpaceDestroy(space);
  dWorldDestroy(world);
}

// Left in the start pose for two seconds, the box stays where the task file puts it: it lies
// flat on the palm, not on the fingers.
TEST(BoxTask, RestsStablyOnThePalm) {
  const Assets assets = load_assets(kAssets, "box");
  Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  const int steps = static_cast<int>(std::lround(2.0 / sim.dt()));
  for (int i = 0; i < steps; ++i) sim.step();
  const ObjectState s = sim.object_state();
  EXPECT_LT(s.position.norm(), 1e-3);
  EXPECT_LT(rotation_angle_between(Eigen::Quaterniond::Identity(), s.orientation), 0.01);
  EXPECT_LT(s.linear_velocity.norm(), 1e-3);
  EXPECT_FALSE(assets.task->dropped(s));
}

// Face N's goal turns that face's normal onto the view direction by the shortest rotation; face
// 1 is up at the start and the faces are numbered as on a die.
TEST(BoxTask, AFaceGoalTurnsThatFaceTowardTheViewer) {
  const BoxTask task = shipped_box();
  ASSERT_EQ(task.face_count(), 6);
  for (int face = 1; face <= 6; ++face) {
    const Goal g = task.face_goal(face);
    const Eigen::Vector3d normal = box_face_normal(face);
    EXPECT_TRUE((g.rotation * normal).isApprox(task.view_direction(), 1e-12)) << face;
    EXPECT_NEAR(box_face_normal(7 - face).dot(normal), -1, 0) << face;
    const double shortest = std::acos(std::clamp(normal.dot(task.view_direction()), -1.0, 1.0));
    EXPECT_NEAR(rotation_angle_between(Eigen::Quaterniond::Identity(), g.rotation), shortest, 1e-9)
        << face;
    EXPECT_EQ(g.offset, Eigen::Vector3d::Zero());
  }
  EXPECT_TRUE(task.face_goal(1).rotation.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_THROW(task.face_goal(0), std::invalid_argument);
  EXPECT_THROW(task.face_goal(7), std::invalid_argument);
}

// A face goal asks for the box's centre where the box rests on the opposite face: half the edge
// along the face's normal above the palm, so 1.5 cm (the start's 3 cm edge) plus 0.5 cm for faces
// 2 and 5 (the 4 cm edge up) and 1 cm for faces 3 and 4 (the 5 cm edge up). A box standing in a
// goal's place is at it, and its position error is measured from there.
TEST(BoxTask, AFaceGoalAsksForTheHeightTheBoxRestsAt) {
  const BoxTask task = shipped_box();
  const Eigen::Vector3d up = task.settings().goal.palm_normal;
  ASSERT_TRUE(up.isApprox(Eigen::Vector3d::UnitZ()));
  const double lift[7] = {0, 0, 0.005, 0.010, 0.010, 0.005, 0};
  for (int face = 1; face <= 6; ++face) {
    const Goal g = task.face_goal(face);
    EXPECT_LT((task.goal_position(g) - lift[face] * up).norm(), 1e-12) << face;
    ObjectState standing;
    standing.orientation = g.rotation;
    standing.position = lift[face] * up;
    EXPECT_NEAR(task.position_error(standing, g), 0, 1e-12) << face;
    EXPECT_NEAR(task.goal_ratio(standing, g), 0, 1e-9) << face;
  }
  // Tilted 45 degrees about x the box stands on an edge: its half extent along z is
  // (0.05 sin 45 + 0.03 cos 45) / 2, and an offset in the plane is kept as it is.
  Goal tilted;
  tilted.rotation = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX());
  tilted.offset = Eigen::Vector3d(0.004, -0.003, 0);
  const double edge = 0.5 * (0.05 + 0.03) * std::sqrt(0.5) - 0.015;
  EXPECT_TRUE(
      task.goal_position(tilted).isApprox(Eigen::Vector3d(0.004, -0.003, edge), 1e-12));
  // The ball is the same everywhere: its goal is its offset.
  const Assets ball = load_assets(kAssets, "ball");
  EXPECT_EQ(ball.task->goal_position(tilted), tilted.offset);
}

TEST(BoxTask, AGoalsFileCanNameAFace) {
  const BoxTask task = shipped_box();
  const nlohmann::json face = {{"face", 3}, {"pos", {0.002, 0.001, 0}}};
  const Goal g = task.goal_from_json(JsonReader(face, "goals.jsonl:1"));
  EXPECT_TRUE(g.rotation.isApprox(task.face_goal(3).rotation));
  EXPECT_EQ(g.offset, Eigen::Vector3d(0.002, 0.001, 0));
  const nlohmann::json out_of_range = {{"face", 7}};
  EXPECT_THROW(task.goal_from_json(JsonReader(out_of_range, "goals.jsonl:2")), AssetError);
  const nlohmann::json both = {{"face", 2}, {"quat", {1, 0, 0, 0}}};
  EXPECT_THROW(task.goal_from_json(JsonReader(both, "goals.jsonl:3")), AssetError);
}

TEST(BoxTask, ItsFileIsChecked) {
  EXPECT_NE(error_of_box_with([](nlohmann::json& d) {
              d["object"]["radius"] = 0.03;
            }).find("object.radius: expected half the box's diagonal"),
            std::string::npos);
  EXPECT_NE(error_of_box_with([](nlohmann::json& d) {
              d["object"]["size"] = {0.04, 0, 0.03};
            }).find("object.size"),
            std::string::npos);
  EXPECT_NE(error_of_box_with([](nlohmann::json& d) {
              d["goal"]["view_direction"] = {0, 0, 0};
            }).find("goal.view_direction: expected a non-zero direction"),
            std::string::npos);
  EXPECT_NE(error_of_box_with([](nlohmann::json& d) {
              d["object"]["shape"] = "free_sphere";
            }).find("expected \"free_box\""),
            std::string::npos);
}

}  // namespace
}  // namespace fg
