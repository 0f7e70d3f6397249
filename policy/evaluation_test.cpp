// Eval bookkeeping (policy/evaluation.cpp): goals met at the start are counted apart and left
// out of the non-trivial success rate; a sequence's streaks.
#include "policy/evaluation.h"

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

}  // namespace
}  // namespace fg
