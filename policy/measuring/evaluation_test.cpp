// Eval bookkeeping (policy/measuring/evaluation.cpp): goals met at the start are counted apart and
// left out of the non-trivial success rate; failures by cause; a sequence's streaks.
#include "policy/measuring/evaluation.h"

#include <gtest/gtest.h>

namespace fg {
namespace {

GoalResult result(bool success, bool met_at_start, bool dropped = false) {
  GoalResult r;
  r.success = success;
  r.met_at_start = met_at_start;
  r.dropped = dropped;
  r.time_to_goal = success ? 1.0 : -1;
  return r;
}

TEST(Summarize, GoalsMetAtTheStartAreCountedApart) {
  // Two free successes, and one success, one failure and one drop among the other three.
  const EvalSummary s = summarize({result(true, true), result(true, true), result(true, false),
                                   result(false, false), result(false, false, true)});
  EXPECT_DOUBLE_EQ(s.success_rate, 3.0 / 5);
  EXPECT_EQ(s.already_met, 2);
  EXPECT_DOUBLE_EQ(s.success_rate_nontrivial, 1.0 / 3);
  EXPECT_EQ(s.drops, 1);
}

// A failure is a drop, a miss while holding (outside the success tolerance) or a miss while the
// object was still being moved; a dropped goal counts only as a drop.
TEST(Summarize, FailuresAreCountedByCause) {
  GoalResult held = result(false, false);
  held.held_at_end = true;
  GoalResult held_and_dropped = result(false, false, true);
  held_and_dropped.held_at_end = true;
  GoalResult reached = result(true, false);
  reached.held_at_end = true;
  const EvalSummary s = summarize({held, held, result(false, false), held_and_dropped, reached});
  EXPECT_EQ(s.drops, 1);
  EXPECT_EQ(s.missed_holding, 2);
  EXPECT_EQ(s.missed_moving, 1);
}

TEST(Summarize, EveryGoalMetAtTheStartHasNoNontrivialRate) {
  const EvalSummary s = summarize({result(true, true)});
  EXPECT_EQ(s.already_met, 1);
  EXPECT_EQ(s.success_rate_nontrivial, -1);
}

TEST(Summarize, TheFirstAndTheLongestStreakOfASequence) {
  const EvalSummary s = summarize({result(true, false), result(true, true), result(false, false),
                                   result(true, false), result(true, false), result(true, false),
                                   result(false, false, true), result(true, false)});
  EXPECT_EQ(s.consecutive_successes, 2);
  EXPECT_EQ(s.longest_streak, 3);
}

// Nearest-rank percentiles over every goal, the dropped one included: for errors sorted
// ascending e1..e5, the median is e3 (rank ceil(0.5 * 5)) and the 90th percentile e5 (rank
// ceil(0.9 * 5)).
TEST(Summarize, FinalErrorPercentilesAreNearestRankOverEveryGoal) {
  const double rotation[] = {0.30, 0.02, 2.50, 0.08, 0.05};
  const double position[] = {0.004, 0.001, 0.060, 0.003, 0.002};
  std::vector<GoalResult> results;
  for (int i = 0; i < 5; ++i) {
    GoalResult r = result(rotation[i] <= 0.1, false, i == 2);
    r.final_rotation_error = rotation[i];
    r.final_position_error = position[i];
    results.push_back(r);
  }
  const EvalSummary s = summarize(results);
  EXPECT_DOUBLE_EQ(s.median_rotation_error, 0.08);
  EXPECT_DOUBLE_EQ(s.p90_rotation_error, 2.50);
  EXPECT_DOUBLE_EQ(s.median_position_error, 0.003);
  EXPECT_DOUBLE_EQ(s.p90_position_error, 0.060);
  // Ten goals: the median is the 5th smallest, the 90th percentile the 9th.
  results.clear();
  for (int i = 10; i >= 1; --i) {
    GoalResult r = result(true, false);
    r.final_rotation_error = 0.01 * i;
    results.push_back(r);
  }
  EXPECT_DOUBLE_EQ(summarize(results).median_rotation_error, 0.05);
  EXPECT_DOUBLE_EQ(summarize(results).p90_rotation_error, 0.09);
  EXPECT_EQ(summarize({}).median_rotation_error, -1);
}

}  // namespace
}  // namespace fg
