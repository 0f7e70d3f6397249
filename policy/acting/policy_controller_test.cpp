// The stored action (policy/acting/policy_controller.cpp): the library's recorded cycle when it has
// one predicted to make progress; when it abstains, a cycle that stays near the goal and the
// k-NN's action elsewhere.
#include "policy/acting/policy_controller.h"

#include <gtest/gtest.h>

namespace fg {
namespace {

// A library with one record from exactly the start state, which turned the ball away from any
// goal about +x, so that choose() abstains there.
CycleLibrary library_that_abstains(const Simulation& sim, double stay_ratio) {
  CycleRecord away;
  away.q = away.q_end = sim.joint_angles();
  away.position = sim.object_state().position;
  away.rotation = Eigen::Vector3d(-0.3, 0, 0);
  for (JointVector& p : away.poses.pose) p = sim.joint_angles();
  CycleLibraryParams params;
  params.fallback_margin = 0;
  params.stay_ratio = stay_ratio;
  CycleLibrary library(params);
  library.add(away);
  return library;
}

TEST(StoredPoses, TheKnnActsWhereTheLibraryKnowsNothingBetter) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  PolicyFile policy = load_policy_file(shipped_policy_path(assets), assets);
  const Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  Goal goal = assets.task->default_goal();
  goal.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));

  PolicyFile knn_only = policy;
  knn_only.library = CycleLibrary();
  const GaitPoses knn = stored_poses(knn_only, assets.hand, sim, goal);

  policy.library = library_that_abstains(sim, 0);
  const GaitPoses chosen = stored_poses(policy, assets.hand, sim, goal);
  EXPECT_TRUE(chosen == knn);
  EXPECT_FALSE(chosen == policy.library.record(0).poses);

  CycleLibraryParams params = policy.library.params();
  params.fallback_margin = -1e6;
  policy.library.set_params(params);
  EXPECT_TRUE(stored_poses(policy, assets.hand, sim, goal) == policy.library.record(0).poses);
}

Goal rotation_goal_about_x(const Task& task, double angle) {
  Goal goal = task.default_goal();
  goal.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
  goal.offset.setZero();
  return goal;
}

TEST(StoredPoses, TheHandStaysWhereNothingBetterIsKnownWithinTheStayRatio) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  PolicyFile policy = load_policy_file(shipped_policy_path(assets), assets);
  const Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  const double tolerance = assets.task->pose_goal()->tolerance_rotation;
  const double stay_ratio = 1.11;
  policy.library = library_that_abstains(sim, stay_ratio);
  PolicyFile knn_only = policy;
  knn_only.library = CycleLibrary();

  // Just outside the controller's tolerance, inside the stay ratio: all three poses are the
  // targets the hand tracks now.
  const Goal near = rotation_goal_about_x(*assets.task, 1.05 * tolerance);
  ASSERT_GT(assets.task->goal_ratio(sim.object_state(), near), 1.0);
  ASSERT_LE(assets.task->goal_ratio(sim.object_state(), near), stay_ratio);
  const GaitPoses stay = stored_poses(policy, assets.hand, sim, near);
  for (const JointVector& pose : stay.pose) EXPECT_EQ(pose, sim.targets());
  EXPECT_FALSE(stay == stored_poses(knn_only, assets.hand, sim, near));

  // Beyond the stay ratio the k-NN acts, as it does with a stay ratio of 0.
  const Goal far = rotation_goal_about_x(*assets.task, 1.2 * tolerance);
  ASSERT_GT(assets.task->goal_ratio(sim.object_state(), far), stay_ratio);
  EXPECT_TRUE(stored_poses(policy, assets.hand, sim, far) ==
              stored_poses(knn_only, assets.hand, sim, far));
  policy.library = library_that_abstains(sim, 0);
  EXPECT_TRUE(stored_poses(policy, assets.hand, sim, near) ==
              stored_poses(knn_only, assets.hand, sim, near));
}

// While the ball rolls faster than settle_speed the hand waits a cycle instead of replaying the
// record the library chooses; once it is slower, or with settle_speed 0, the record runs.
TEST(StoredPoses, TheHandWaitsForARollingBallToSettle) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  PolicyFile policy = load_policy_file(shipped_policy_path(assets), assets);
  Simulation sim(assets.hand, assets.world, *assets.task, assets.start_pose());
  const Goal far = rotation_goal_about_x(*assets.task, 1.0);
  CycleLibraryParams params = policy.library.params();
  params.settle_speed = 0.03;
  policy.library.set_params(params);
  const GaitPoses at_rest = stored_poses(policy, assets.hand, sim, far);
  EXPECT_FALSE(at_rest.pose[1] == sim.targets()) << "the library chose a record at rest";

  sim.push_object(Eigen::Vector3d(0.006, 0, 0), Eigen::Vector3d::Zero());  // 10 cm/s for 60 g
  sim.step();
  ASSERT_GT(sim.object_state().linear_velocity.norm(), params.settle_speed);
  const GaitPoses rolling = stored_poses(policy, assets.hand, sim, far);
  for (const JointVector& pose : rolling.pose) EXPECT_EQ(pose, sim.targets());

  params.settle_speed = 0;
  policy.library.set_params(params);
  EXPECT_FALSE(stored_poses(policy, assets.hand, sim, far).pose[1] == sim.targets());
}

// A cycle that stays keeps the ball where it is: the hand is at rest in its start pose, so
// tracking the same targets through approach, actuate and release moves nothing.
TEST(StoredPoses, ACycleThatStaysLeavesTheBallInPlace) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  PolicyFile policy = load_policy_file(shipped_policy_path(assets), assets);
  const Goal near =
      rotation_goal_about_x(*assets.task, 1.05 * assets.task->pose_goal()->tolerance_rotation);
  Episode episode(assets, near);
  // Let the ball settle in the start pose first.
  for (int i = 0; i < 60; ++i) episode.step();
  const ObjectState before = episode.sim().object_state();
  const JointVector held = episode.sim().targets();
  policy.library = library_that_abstains(episode.sim(), 1.11);
  episode.set_action_source(policy_action_source(policy, assets.hand));
  for (int i = 0; i < 1000 && episode.controller().cycles < 1; ++i) episode.step();
  ASSERT_EQ(episode.controller().cycles, 1);
  // Both cycles so far stayed: the poses are the targets the hand held before, not the record's.
  for (const JointVector& pose : episode.current_poses().pose) EXPECT_EQ(pose, held);
  const ObjectState after = episode.sim().object_state();
  EXPECT_LT((after.position - before.position).norm(), 1e-3);
  EXPECT_LT(rotation_angle_between(after.orientation, before.orientation), 0.02);
}

}  // namespace
}  // namespace fg
