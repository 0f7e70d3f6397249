// `fingergait eval` and `run --policy` with the shipped policies, with bars lower than the
// issue's measured ones (the note has the full 100-goal figures): a regression net, not a
// measurement.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using fg::test::Outcome;

Outcome run(const std::string& args) { return fg::test::run_fingergait(args, "2>/dev/null"); }

TEST(EvalCli, ShippedKnobPolicyReachesMostGoals) {
  const Outcome o = run("eval --task knob --goals 12 --seed 7 --json");
  ASSERT_EQ(o.status, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["goals"].size(), 12u);
  const auto& s = j["summary"];
  for (const char* key :
       {"success_rate", "median_time_to_goal", "p90_time_to_goal", "mean_cycles", "drops"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_GE(s["success_rate"].get<double>(), 0.75);
  // Goals across [-pi, pi] need several cycles: finger gaiting, not one push.
  EXPECT_GT(s["mean_cycles"].get<double>(), 1.0);
}

// Bookkeeping of a ball evaluation, with the policy's actions replayed as stored (--refine 0, the
// fast path): results and summary agree, errors and times match the success flags.
TEST(EvalCli, BallResultsAreConsistent) {
  const Outcome o = run("eval --task ball --goals 6 --seed 4 --refine 0 --json");
  ASSERT_EQ(o.status, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["goals"].size(), 6u);
  int drops = 0, successes = 0;
  for (const auto& g : j["goals"]) {
    drops += g["dropped"].get<bool>();
    if (g["success"].get<bool>()) {
      ++successes;
      EXPECT_FALSE(g["dropped"].get<bool>());
      EXPECT_LE(g["rotation_error"].get<double>(), 0.1);
      EXPECT_LE(g["position_error"].get<double>(), 0.01);
      EXPECT_GE(g["time_to_goal"].get<double>(), 0.0);
    } else {
      EXPECT_EQ(g["time_to_goal"].get<double>(), -1.0);
    }
    EXPECT_LE(g["goal"]["pos"][0].get<double>() * g["goal"]["pos"][0].get<double>(), 0.01 * 0.01);
  }
  EXPECT_EQ(j["summary"]["drops"].get<int>(), drops);
  EXPECT_DOUBLE_EQ(j["summary"]["success_rate"].get<double>(), successes / 6.0);
}

// --min-goal-rotation draws goals again until they are that far from the start: none is free,
// and the summary's error percentiles are those of the goals listed.
TEST(EvalCli, MinGoalRotationLeavesNoFreeGoals) {
  const Outcome o =
      run("eval --task ball --goals 8 --seed 3 --min-goal-rotation 2.5 --refine 0 --seconds 0.5 "
          "--json");
  ASSERT_EQ(o.status, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  std::vector<double> errors;
  for (const auto& g : j["goals"]) {
    const double w = std::abs(g["goal"]["quat"][0].get<double>());
    EXPECT_GE(2 * std::acos(std::min(1.0, w)), 2.5 - 1e-9);
    EXPECT_EQ(g["goal"]["pos"][2].get<double>(), 0.0);  // in the palm plane
    errors.push_back(g["rotation_error"].get<double>());
  }
  EXPECT_EQ(j["summary"]["already_met"].get<int>(), 0);
  std::sort(errors.begin(), errors.end());
  EXPECT_DOUBLE_EQ(j["summary"]["median_rotation_error"].get<double>(), errors[3]);
  EXPECT_DOUBLE_EQ(j["summary"]["p90_rotation_error"].get<double>(), errors[7]);
  EXPECT_EQ(run("eval --task ball --goals 2 --min-goal-rotation 4").status, 2);  // beyond pi
  EXPECT_DOUBLE_EQ(j["summary"]["success_rotation"].get<double>(), 0.1);         // the task's
}

// --success-rotation and --success-position measure the same episodes at another tolerance: the
// physics (state hash) is the same, the successes are those within it at the end.
TEST(EvalCli, ASuccessToleranceOverrideJudgesTheSameEpisodes) {
  const std::string args = "eval --task ball --goals 4 --seed 2 --refine 0 --seconds 2 --json";
  const Outcome tight = run(args);
  const Outcome loose = run(args + " --success-rotation 0.4 --success-position 0.02");
  ASSERT_EQ(tight.status, 0) << tight.out;
  ASSERT_EQ(loose.status, 0) << loose.out;
  const auto t = nlohmann::json::parse(tight.out);
  const auto l = nlohmann::json::parse(loose.out);
  EXPECT_EQ(t["summary"]["state_hash"], l["summary"]["state_hash"]);
  EXPECT_DOUBLE_EQ(l["summary"]["success_rotation"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(l["summary"]["success_position"].get<double>(), 0.02);
  for (size_t i = 0; i < l["goals"].size(); ++i) {
    const auto& g = l["goals"][i];
    EXPECT_EQ(g["success"].get<bool>(), !g["dropped"].get<bool>() &&
                                            g["rotation_error"].get<double>() <= 0.4 &&
                                            g["position_error"].get<double>() <= 0.02);
  }
  EXPECT_EQ(run("eval --task ball --goals 2 --success-rotation 0").status, 2);
}

// The shipped ball policy with the task's pipelined planner (budgeted, deterministic) rolls the
// ball to goals 50, 72 and 78 degrees away in two or more cycles each (goals of `eval --goals
// 100 --seed 1`; all three are reached, the bar is lower to catch regressions, not to measure).
TEST(EvalCli, ShippedBallPolicyRollsTheBallToGoalsOverSeveralCycles) {
  const fs::path dir = fs::temp_directory_path() / ("fg_ball_goals_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string goals = (dir / "goals.jsonl").string();
  std::ofstream(goals)
      << R"({"pos": [-0.0016266294128208614, -0.005567326520132075, 0.0], "quat": [0.9061007759874142, 0.34463799301998455, 0.2170565868524521, 0.11442235632133603]})"
      << "\n"
      << R"({"pos": [-0.004279163692936378, -0.004601209916810392, 0.0], "quat": [0.8075203491269709, -0.1327833182711288, 0.49309954405131917, -0.29518183513072815]})"
      << "\n"
      << R"({"pos": [0.004358800757127163, -0.0017951553108841933, 0.0], "quat": [0.7771312084653084, 0.5140912432218266, 0.14302556420857682, 0.33364796785639883]})"
      << "\n";
  const Outcome o = run("eval --task ball --goals-file " + goals + " --json");
  fs::remove_all(dir);
  ASSERT_EQ(o.status, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_TRUE(j["summary"].contains("refine"));  // the task's section turned it on
  EXPECT_GE(j["summary"]["planner"]["planned"].get<int>(), 1);
  EXPECT_GE(j["summary"]["success_rate"].get<double>(), 0.6);
  EXPECT_EQ(j["summary"]["drops"].get<int>(), 0);
  EXPECT_GE(j["summary"]["mean_cycles"].get<double>(), 2.0);
}

// The shipped ball policy replays its own stored actions (no search at all) to goals 60-177
// degrees away at the task's tolerance (0.1 rad and 1 cm, held), without a drop: four goals of
// `eval --goals 40 --seed 1 --min-goal-rotation 0.5 --refine 0` that it reaches there, each in
// a 20 s episode. Replay is deterministic, so all four must hold.
TEST(EvalCli, ShippedBallPolicyReachesFarGoalsAtTheTaskToleranceFromItsStoredActions) {
  const fs::path dir = fs::temp_directory_path() / ("fg_ball_stored_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string goals = (dir / "goals.jsonl").string();
  std::ofstream(goals)
      << R"({"pos": [-0.008590648815347766, 0.003926601525292101, 0.0], "quat": [0.026133833962288997, -0.8259297314408892, 0.1370298612047676, 0.546241630217447]})"
      << "\n"
      << R"({"pos": [-0.006705188797804833, -0.006375664919233231, 0.0], "quat": [0.14964484876159456, 0.6883929352930851, 0.6871434582443852, -0.17763854781447763]})"
      << "\n"
      << R"({"pos": [-0.002543267340040115, -0.004078710102513756, 0.0], "quat": [0.762154628006558, 0.36027362929998674, 0.001376214034891197, -0.5378859926361079]})"
      << "\n"
      << R"({"pos": [0.0003368817182512427, -0.0043676998247260115, 0.0], "quat": [0.8675166166105228, 0.20153017380085847, 0.4520029155794351, -0.04993869501816203]})"
      << "\n";
  const Outcome o = run("eval --task ball --goals-file " + goals + " --refine 0 --json");
  fs::remove_all(dir);
  ASSERT_EQ(o.status, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_FALSE(j["summary"].contains("refine"));
  EXPECT_EQ(j["summary"]["already_met"].get<int>(), 0);
  EXPECT_EQ(j["summary"]["success_rate_nontrivial"].get<double>(), 1.0);
  EXPECT_EQ(j["summary"]["drops"].get<int>(), 0);
  EXPECT_LE(j["summary"]["p90_rotation_error"].get<double>(), 0.1);
  for (const auto& g : j["goals"]) EXPECT_LE(g["rotation_error"].get<double>(), 0.1);
}

// Pushed once a second on average (the knob task's "perturb" section), the shipped knob policy
// still turns the dial to its goals; the pushes are counted and do not depend on the threads.
TEST(EvalCli, PerturbedKnobEpisodesStillReachTheirGoals) {
  nlohmann::json runs[2];
  for (int threads : {1, 2}) {
    const Outcome o = run("eval --task knob --goals 6 --seed 4 --perturb --json --threads " +
                          std::to_string(threads));
    ASSERT_EQ(o.status, 0) << o.out;
    runs[threads - 1] = nlohmann::json::parse(o.out);
  }
  const auto& s = runs[0]["summary"];
  EXPECT_GT(s["pushes"].get<int>(), 6);
  EXPECT_GE(s["success_rate"].get<double>(), 5.0 / 6);
  for (const auto& g : runs[0]["goals"]) EXPECT_TRUE(g.contains("pushes"));
  EXPECT_EQ(s["state_hash"], runs[1]["summary"]["state_hash"]);
  // Without --perturb nothing is pushed and nothing is reported.
  const Outcome calm = run("eval --task knob --goals 2 --seed 4 --json");
  EXPECT_FALSE(nlohmann::json::parse(calm.out)["summary"].contains("pushes"));
}

TEST(EvalCli, SequentialGoalsReportConsecutiveSuccesses) {
  const Outcome o = run("eval --task knob --goals 3 --seed 2 --sequential --json");
  ASSERT_EQ(o.status, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_TRUE(j["summary"].contains("consecutive_successes"));
  EXPECT_GE(j["summary"]["consecutive_successes"].get<int>(), 1);
}

// `soak` (scripts/soak.sh): samples of resident memory over a span of simulated time, the same
// run for the same seed, and a span too long to be meant is an error.
TEST(EvalCli, SoakSamplesMemoryAndRepeatsForTheSameSeed) {
  const std::string args = "soak --task knob --seconds 30 --sample-every 10 --seed 3 --json";
  const Outcome a = run(args), b = run(args);
  ASSERT_EQ(a.status, 0) << a.out;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  const auto& s = ja["summary"];
  EXPECT_GE(s["simulated_seconds"].get<double>(), 30);
  EXPECT_GE(s["goals"].get<int>(), 3);
  EXPECT_GT(s["pushes"].get<int>(), 0);  // the knob task's perturb section
  EXPECT_GT(s["rss_kib"].get<long>(), 1000);
  EXPECT_GE(ja["samples"].size(), 4u);
  EXPECT_EQ(s["state_hash"], jb["summary"]["state_hash"]);
  const Outcome endless = fg::test::run_fingergait("soak --task knob --seconds 1e9", "2>&1");
  EXPECT_EQ(endless.status, 2);
  EXPECT_NE(endless.out.find("--seconds"), std::string::npos) << endless.out;
}

TEST(EvalCli, GoalsFileIsReadAndCheckedLineByLine) {
  const fs::path dir = fs::temp_directory_path() / ("fg_eval_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string good = (dir / "good.jsonl").string(), bad = (dir / "bad.jsonl").string();
  std::ofstream(good) << "{\"angle\": 0.8}\n\n{\"angle\": -0.6}\n";
  std::ofstream(bad) << "{\"angle\": 0.8}\n{\"angle\": 9}\n";
  const Outcome ok = run("eval --task knob --goals-file " + good + " --json");
  ASSERT_EQ(ok.status, 0);
  EXPECT_EQ(nlohmann::json::parse(ok.out)["goals"].size(), 2u);
  FILE* p = popen(
      (std::string(FG_CLI_BINARY) + " eval --task knob --goals-file " + bad + " 2>&1 >/dev/null")
          .c_str(),
      "r");
  char line[1024] = {};
  ASSERT_NE(fgets(line, sizeof line, p), nullptr);
  EXPECT_NE(std::string(line).find("bad.jsonl:2"), std::string::npos) << line;
  EXPECT_EQ(WEXITSTATUS(pclose(p)), 2);
  fs::remove_all(dir);
}

TEST(EvalCli, RunWithThePolicyTurnsTheKnobToItsGoal) {
  const Outcome o = run("run --task knob --policy --goal -1.2 --seconds 6 --json");
  ASSERT_EQ(o.status, 0) << o.out;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_LT(j["task_error"].get<double>(), 0.1);
  EXPECT_GE(j["cycles"].get<int>(), 1);
}

// --refine searches around the policy's action each cycle; the summary says with what budget,
// and a refined run is the same for any thread count.
TEST(EvalCli, RefinedEvalReportsItsBudgetAndIsThreadIndependent) {
  const std::string args =
      "eval --task knob --goals 2 --seed 3 --refine 1 --refine-lambda 6 --json";
  const Outcome one = run(args + " --threads 1"), two = run(args + " --threads 2");
  ASSERT_EQ(one.status, 0) << one.out;
  ASSERT_EQ(two.status, 0) << two.out;
  const auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  EXPECT_EQ(a["summary"]["refine"]["generations"].get<int>(), 1);
  EXPECT_EQ(a["summary"]["refine"]["lambda"].get<int>(), 6);
  EXPECT_EQ(a["goals"], b["goals"]);
  EXPECT_NE(run("eval --task knob --goals 2 --refine -1").status, 0);
  EXPECT_NE(run("run --task knob --refine 2").status, 0);  // nothing to refine without a policy
}

}  // namespace
