// Growing a cycle library (policy/learning/library_training.cpp): every stage adds the cycles its
// episodes ran, the rounds run the library's own recorded poses, the records chain end to
// start within an episode, and the result is the same for any thread count.
#include "policy/learning/library_training.h"

#include <gtest/gtest.h>

#include "policy/acting/policy_controller.h"

namespace fg {
namespace {

LibraryTrainingParams tiny_run() {
  LibraryTrainingParams p;
  p.base_goals = 2;
  p.planner_goals = 1;
  p.rounds = 1;
  p.goals_per_round = 2;
  p.sequential_rounds = 1;
  p.goals_per_sequence = 2;
  p.tight_rounds = 1;
  p.tight_hold = 0.02;
  p.pushed_rounds = 1;
  p.push_rate = 2;
  return p;
}

RefineParams tiny_planner() {
  RefineParams r;
  r.generations = 1;
  r.lambda = 4;
  r.neighbours = 2;
  r.rollouts_per_second = 20;
  return r;
}

// The shipped ball policy without its library: the k-NN a library is grown on.
PolicyFile base_policy(const Assets& assets) {
  PolicyFile p = load_policy_file(shipped_policy_path(assets), assets);
  p.library = CycleLibrary();
  return p;
}

TEST(LibraryTraining, StagesAddTheirCyclesTheSameForAnyThreadCount) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  const PolicyFile base = base_policy(assets);
  std::vector<CycleRecord> records[2];
  for (int threads : {1, 2}) {
    const LibraryTrainer trainer(assets, base, tiny_run(), tiny_planner(), threads, 3);
    ASSERT_EQ(trainer.stages(), 6);
    EXPECT_EQ(trainer.stage_name(2), "round 1");
    EXPECT_EQ(trainer.stage_name(3), "sequential round 1");
    EXPECT_EQ(trainer.stage_name(4), "tight round 1");
    EXPECT_EQ(trainer.stage_name(5), "pushed round 1");
    PolicyFile policy = trainer.start(CycleLibraryParams{});
    size_t before_round = 0;
    for (int stage = 0; stage < trainer.stages(); ++stage) {
      if (stage == 2) before_round = policy.library.size();
      const LibraryStage s = trainer.run_stage(stage, policy);
      EXPECT_GT(s.records, 0) << s.name;
      EXPECT_EQ(s.goals, stage == 1 ? 1 : 2);
      EXPECT_EQ(s.name, trainer.stage_name(stage));
    }
    // The rounds ran the library: each of their cycles replays poses recorded before them.
    ASSERT_GT(before_round, 0u);
    for (size_t i = before_round; i < policy.library.size(); ++i) {
      bool found = false;
      for (size_t j = 0; j < before_round && !found; ++j)
        found = policy.library.record(i).poses == policy.library.record(j).poses;
      EXPECT_TRUE(found) << "record " << i;
    }
    records[threads - 1] = policy.library.records();
  }
  ASSERT_EQ(records[0].size(), records[1].size());
  for (size_t i = 0; i < records[0].size(); ++i)
    EXPECT_TRUE(records[0][i] == records[1][i]) << "record " << i;
}

// A tight round runs with the hand holding within tight_hold, not the task's tolerance: held at
// any rotation (pi), the same goals take fewer cycles than at the task's 0.09 rad, where the
// hand must also turn the ball (both rounds are stage 2, so their goals are the same).
TEST(LibraryTraining, ATightRoundHoldsWithinItsOwnTolerance) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  const PolicyFile base = base_policy(assets);
  LibraryTrainingParams p = tiny_run();
  p.base_goals = 0;
  p.planner_goals = 0;
  p.rounds = 0;
  p.pushed_rounds = 0;
  int records[2];
  for (int tight : {0, 1}) {
    p.sequential_rounds = 1 - tight;
    p.tight_rounds = tight;
    p.tight_hold = M_PI;
    const LibraryTrainer trainer(assets, base, p, tiny_planner(), 1, 3);
    PolicyFile policy = trainer.start(CycleLibraryParams{});
    const LibraryStage s = trainer.run_stage(2, policy);
    EXPECT_EQ(s.name, tight ? "tight round 1" : "sequential round 1");
    records[tight] = s.records;
  }
  EXPECT_LT(records[1], records[0]);
}

// Within one episode (here without a hold at the goal: 2.8 rad is far more than 2 s of cycles
// turn the ball), a cycle starts where the one before it ended.
TEST(LibraryTraining, AnEpisodesRecordsChainEndToStart) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  const PolicyFile base = base_policy(assets);
  EvalParams eval = load_eval_params(assets.task->config());
  eval.seconds = 2;
  Goal far;
  far.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(2.8, Eigen::Vector3d(1, 1, 0).normalized()));
  std::vector<std::vector<CycleRecord>> recorded;
  const std::vector<GoalResult> r = evaluate_goals(assets, base, {far}, eval, 1, {}, &recorded);
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(recorded.size(), 1u);
  const std::vector<CycleRecord>& cycles = recorded[0];
  ASSERT_GE(cycles.size(), 2u);
  EXPECT_LE(static_cast<int>(cycles.size()), r[0].cycles + 1);
  for (size_t i = 1; i < cycles.size(); ++i)
    EXPECT_LT((cycles[i].q - cycles[i - 1].q_end).cwiseAbs().maxCoeff(), 1e-12) << i;
}

// A cycle that a push landed in did not do what its poses do, so it is no record: pushed about
// five times a second, an episode keeps fewer records than it ran cycles, while unpushed it keeps
// one per cycle (the unfinished last one forgotten).
TEST(LibraryTraining, APushedCycleIsNotRecorded) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  const PolicyFile base = base_policy(assets);
  Goal far;
  far.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(2.8, Eigen::Vector3d(1, 1, 0).normalized()));
  for (const double rate : {0.0, 5.0}) {
    EvalParams eval = load_eval_params(assets.task->config());
    eval.seconds = 2;
    eval.perturb = {rate, 0.001};
    std::vector<std::vector<CycleRecord>> recorded;
    const std::vector<GoalResult> r = evaluate_goals(assets, base, {far}, eval, 1, {}, &recorded);
    ASSERT_EQ(recorded.size(), 1u);
    ASSERT_FALSE(r[0].dropped);
    ASSERT_GE(r[0].cycles, 4);
    if (rate == 0) {
      EXPECT_EQ(r[0].pushes, 0);
      EXPECT_EQ(static_cast<int>(recorded[0].size()), r[0].cycles);
    } else {
      EXPECT_GE(r[0].pushes, 3);
      EXPECT_LT(static_cast<int>(recorded[0].size()), r[0].cycles);
    }
  }
}

}  // namespace
}  // namespace fg
