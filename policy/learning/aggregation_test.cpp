// Dataset aggregation (policy/learning/aggregation.cpp): a doomed state keeps its drop-penalty
// value through a checkpoint round trip, and one goal's episode adds labelled states that the
// policy then holds, the same for any thread count.
#include "policy/learning/aggregation.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/asset_error.h"
#include "engine/json_reader.h"

namespace fg {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "." + std::to_string(::getpid()) + ".json"))
      .string();
}

// One round of one episode of at most `max_cycles` cycles, each labelled by a tiny search.
AggregationParams one_goal_params(int max_cycles) {
  AggregationParams params;
  params.rounds = 1;
  params.goals_per_round = 1;
  params.max_cycles = max_cycles;
  params.teacher.generations = 1;
  params.teacher.lambda = 6;
  return params;
}

TEST(Aggregation, DoomedStateKeepsItsLowValueThroughSaveAndLoad) {
  AggregationRun run;
  run.task = "ball";
  run.seed = 7;
  run.asset_hash = 0x0123456789abcdefull;
  run.rounds = 2;
  run.goals_per_round = 3;
  run.goals_per_episode = 4;
  run.round = 1;
  run.next_goal = 2;
  AggregatedState doomed;
  doomed.feature.q.setConstant(0.1);
  doomed.feature.rotation = Eigen::Quaterniond(0.6, 0.8, 0, 0);
  doomed.feature.position = Eigen::Vector3d(0.1, -0.2, 0.3);
  doomed.value = -10;
  doomed.action.setConstant(0.25);
  doomed.doomed = true;
  AggregatedState fine = doomed;
  fine.value = -1.0 / 3;
  fine.doomed = false;
  run.states = {doomed, fine};
  run.log.push_back({0, 1, 4, true, false, 1.5});
  const std::string path = temp_path("aggregation_roundtrip");
  save_aggregation_run(path, run);
  const AggregationRun back = load_aggregation_run(path);
  // Found with tests/fuzz (aggregation_checkpoint): a hash that was not hex threw
  // std::invalid_argument out of --resume instead of naming the field.
  nlohmann::json bad = JsonReader::parse_file(path);
  bad["asset_hash"] = "zz";
  const std::string bad_path = temp_path("aggregation_bad_hash");
  std::ofstream(bad_path) << bad.dump();
  try {
    load_aggregation_run(bad_path);
    ADD_FAILURE() << "a non-hex asset_hash loaded";
  } catch (const AssetError& e) {
    EXPECT_EQ(std::string(e.what()), bad_path + ": asset_hash: expected 16 hexadecimal digits");
  }
  std::filesystem::remove(bad_path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.states.size(), 2u);
  EXPECT_TRUE(back.states[0].doomed);
  EXPECT_EQ(back.states[0].value, -10);
  EXPECT_EQ(back.states[1].value, -1.0 / 3);  // exact doubles
  EXPECT_EQ(back.states[0].action, doomed.action);
  EXPECT_EQ(back.states[0].feature.q, doomed.feature.q);
  EXPECT_EQ(back.round, 1);
  EXPECT_EQ(back.next_goal, 2);
  EXPECT_EQ(back.goals_per_episode, 4);
  EXPECT_EQ(back.asset_hash, run.asset_hash);
  ASSERT_EQ(back.log.size(), 1u);
  EXPECT_EQ(back.log[0].labels, 4);
}

TEST(Aggregation, OneGoalAddsLabelledStatesIndependentOfThreads) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  const PolicyFile base = load_policy_file(shipped_policy_path(assets), assets);
  const AggregationParams params = one_goal_params(2);
  std::vector<AggregationRun> runs;
  for (int threads : {1, 2}) {
    Aggregator aggregator(assets, base, params, threads);
    AggregationRun run = aggregator.start(11);
    aggregator.step(run);
    EXPECT_TRUE(run.finished());
    ASSERT_GE(run.states.size(), 1u);
    EXPECT_EQ(aggregator.policy(run).policy.size(),
              base.policy.size() + static_cast<int>(run.states.size()));
    runs.push_back(run);
  }
  ASSERT_EQ(runs[0].states.size(), runs[1].states.size());
  for (size_t i = 0; i < runs[0].states.size(); ++i) {
    EXPECT_EQ(runs[0].states[i].action, runs[1].states[i].action);
    EXPECT_EQ(runs[0].states[i].value, runs[1].states[i].value);
  }
}

// An episode of two goals labels the cycles of both: the second goal starts where the first
// left the ball, without a reset.
TEST(Aggregation, AnEpisodeOfTwoGoalsLabelsCyclesOfBoth) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  const PolicyFile base = load_policy_file(shipped_policy_path(assets), assets);
  AggregationParams params = one_goal_params(1);
  params.teacher_rounds = 0;
  std::vector<size_t> labels;
  for (int goals : {1, 2}) {
    params.goals_per_episode = goals;
    Aggregator aggregator(assets, base, params, 2);
    AggregationRun run = aggregator.start(5);
    aggregator.step(run);
    ASSERT_TRUE(run.finished());
    ASSERT_FALSE(run.log[0].dropped);
    EXPECT_EQ(run.goals_per_episode, goals);
    labels.push_back(run.states.size());
  }
  // One completed cycle per goal (max_cycles 1). The step that ends a cycle already starts the
  // next one and labels it, so one goal leaves 2 labels and a second goal one cycle more.
  EXPECT_EQ(labels[0], 2u);
  EXPECT_EQ(labels[1], 3u);
}

TEST(Aggregation, PolicyTakesTheSectionsNeighbourCountAndKeepsEveryState) {
  const Assets assets = load_assets(FG_ASSETS_DIR, "ball");
  const PolicyFile base = load_policy_file(shipped_policy_path(assets), assets);
  AggregationParams params;
  params.k = base.policy.k() == 3 ? 4 : 3;
  Aggregator aggregator(assets, base, params, 1);
  AggregationRun run = aggregator.start(3);
  AggregatedState extra;
  extra.value = -2;
  extra.action.setConstant(0.5);
  run.states.push_back(extra);
  const PolicyFile p = aggregator.policy(run);
  EXPECT_EQ(p.policy.k(), params.k);
  ASSERT_EQ(p.policy.size(), base.policy.size() + 1);
  for (int i = 0; i < base.policy.size(); ++i) {
    EXPECT_EQ(p.policy.stored_action(i), base.policy.stored_action(i));
    EXPECT_EQ(p.policy.stored_value(i), base.policy.stored_value(i));
  }
  EXPECT_EQ(p.policy.stored_value(base.policy.size()), -2);
}

TEST(Aggregation, BadSectionNamesTheField) {
  TaskConfig task;
  task.source_file = "tasks/ball.json";
  task.document = nlohmann::json::parse(R"({"aggregate": {"rounds": 0, "teacher_rounds": 1}})");
  try {
    load_aggregation_params(task);
    FAIL() << "accepted rounds = 0";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("rounds"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fg
