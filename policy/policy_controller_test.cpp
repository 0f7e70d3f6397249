// The stored action (policy/policy_controller.cpp): the library's recorded cycle when it has
// one predicted to make progress, the k-NN's action when it abstains.
#include "policy/policy_controller.h"

#include <gtest/gtest.h>

namespace fg {
namespace {

TEST(StoredPoses, TheKnnActsWhereTheLibraryKnowsNothingBetter) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  PolicyFile policy = load_policy_file(shipped_policy_path(assets), assets);
  const Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  Goal goal = assets.task->default_goal();
  goal.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));

  PolicyFile knn_only = policy;
  knn_only.library = CycleLibrary();
  const GaitPoses knn = stored_poses(knn_only, assets.hand, sim, goal);

  // One recorded cycle from exactly this state, which turned the ball away from the goal.
  CycleRecord away;
  away.q = away.q_end = sim.joint_angles();
  away.position = sim.object_state().position;
  away.rotation = Eigen::Vector3d(-0.3, 0, 0);
  for (JointVector& p : away.poses.pose) p = sim.joint_angles();
  CycleLibraryParams params;
  params.fallback_margin = 0;
  policy.library = CycleLibrary(params);
  policy.library.add(away);
  const GaitPoses chosen = stored_poses(policy, assets.hand, sim, goal);
  EXPECT_TRUE(chosen == knn);
  EXPECT_FALSE(chosen == policy.library.record(0).poses);

  params.fallback_margin = -1e6;
  policy.library.set_params(params);
  EXPECT_TRUE(stored_poses(policy, assets.hand, sim, goal) == policy.library.record(0).poses);
}

}  // namespace
}  // namespace fg
