// The knob's object: a dial on a hinge to the world, drawn on a stand that the simulation does
// not have.

#include "engine/tasks/knob.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/assets.h"
#include "engine/simulation.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

// The stand runs from the dial's face away from the hand straight down to the floor, and ends
// in a foot plate wider than the dial.
TEST(KnobTask, StandsOnTheFloorUnderItsFarFace) {
  const Assets a = load_assets(kAssets, "knob");
  const TaskConfig& c = a.task->config();
  Simulation sim(a.hand, a.world, *a.task, a.start_pose());
  EXPECT_TRUE(sim.scenery_cylinders().empty());
  const std::vector<SceneryCylinder> stand = sim.decoration_cylinders();
  ASSERT_EQ(stand.size(), 2u);
  const Eigen::Vector3d centre = sim.object_pose().translation();
  ASSERT_LT(centre.z(), sim.hand_to_world().translation().z());  // the dial is under the palm
  const double height = a.task->angle_goal()->height;
  const Eigen::Vector3d face = centre - Eigen::Vector3d(0, 0, height / 2);
  const auto end = [](const SceneryCylinder& s, double side) {
    return s.pose * Eigen::Vector3d(0, 0, side * s.length / 2);
  };
  const double floor = a.world.floor_height;
  EXPECT_LT((end(stand[0], -1) - face).norm(), 1e-12);
  EXPECT_LT((end(stand[0], 1) - Eigen::Vector3d(face.x(), face.y(), floor)).norm(), 1e-12);
  EXPECT_LT(stand[0].radius, c.object_radius);
  EXPECT_NEAR(end(stand[1], -1).z(), floor, 1e-12);
  EXPECT_GT(end(stand[1], 1).z(), floor);
  EXPECT_GT(stand[1].radius, c.object_radius);
}

}  // namespace
}  // namespace fg
