// Random pushes (engine/perturbation.cpp): a push moves the object by impulse / mass, pushes
// arrive at the asked rate, and the same seed gives the same pushes.
#include "engine/perturbation.h"

#include <gtest/gtest.h>

#include "engine/assets.h"
#include "engine/snapshot.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

TEST(Perturbation, APushChangesTheBallsMomentumByTheImpulse) {
  const Assets a = load_assets(kAssets, "ball");
  Simulation pushed(a.hand, a.world, *a.task, a.start_pose());
  Simulation quiet(a.hand, a.world, *a.task, a.start_pose());
  // The ball lifted half a metre clear of the hand, so no contact takes part of the push.
  SimSnapshot clear = pushed.save();
  clear.bodies[kNumSegments].position[2] += 0.5;
  pushed.restore(clear);
  quiet.restore(clear);
  const Eigen::Vector3d impulse(0.001, 0.003, -0.002);
  pushed.push_object(impulse, Eigen::Vector3d::Zero());
  pushed.step();
  quiet.step();
  // Through the centre: momentum up by exactly the impulse (gravity acts on both), no spin.
  const Eigen::Vector3d dv =
      pushed.object_state().linear_velocity - quiet.object_state().linear_velocity;
  EXPECT_TRUE(dv.isApprox(impulse / a.task->config().object_mass, 1e-9)) << dv.transpose();
  EXPECT_LT((pushed.object_state().angular_velocity - quiet.object_state().angular_velocity).norm(),
            1e-9);
  // Off the centre the same push also spins it.
  Simulation spun(a.hand, a.world, *a.task, a.start_pose());
  spun.restore(clear);
  spun.push_object(impulse, Eigen::Vector3d(0.03, 0, 0));
  spun.step();
  EXPECT_GT((spun.object_state().angular_velocity - quiet.object_state().angular_velocity).norm(),
            0.1);
}

TEST(Perturbation, PushesArriveAtTheRateAndRepeatForTheSeed) {
  const Assets a = load_assets(kAssets, "knob");
  PerturbParams p;
  p.rate = 2;
  p.impulse = 0.01;
  auto count = [&](uint64_t seed) {
    Simulation sim(a.hand, a.world, *a.task, a.start_pose());
    Perturber perturber(p, seed, a.task->config().object_radius);
    for (int i = 0; i < 3000; ++i) {  // 51 simulated seconds
      perturber.before_step(sim);
      sim.step();
    }
    return perturber.pushes();
  };
  const int n = count(4);
  EXPECT_EQ(count(4), n);
  // Poisson with mean 102: well inside 5 standard deviations.
  EXPECT_NEAR(n, 2 * 3000 * a.world.dt, 50);
  EXPECT_NE(count(5), 0);
}

TEST(Perturbation, NoSectionMeansNoPushes) {
  TaskConfig task;
  task.source_file = "tasks/x.json";
  task.document = nlohmann::json::parse(R"({"eval": {}})");
  const PerturbParams p = load_perturb_params(task);
  EXPECT_EQ(p.rate, 0);
  task.document = nlohmann::json::parse(R"({"perturb": {"rate": -1, "impulse": 0.1}})");
  try {
    load_perturb_params(task);
    FAIL() << "accepted a negative rate";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("perturb.rate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fg
