// Soak runs (policy/measuring/soak.cpp): totals add up, samples come in order, a drop puts the
// object back and the run goes on, and the same seed gives the same run.
#include "policy/measuring/soak.h"

#include <gtest/gtest.h>

namespace fg {
namespace {

struct Shipped {
  explicit Shipped(const std::string& task)
      : assets(load_assets(FG_ASSETS_DIR, task)),
        policy(load_policy_file(shipped_policy_path(assets), assets)) {
    params.eval = load_eval_params(assets.task->config());
  }
  Assets assets;
  PolicyFile policy;
  SoakParams params;
};

TEST(Soak, KnobGoalsFollowOneAnotherForTheSimulatedSpan) {
  Shipped knob("knob");
  knob.params.seconds = 40;
  knob.params.sample_every = 10;
  knob.params.eval.perturb = {1.0, 0.02};
  int calls = 0;
  const SoakReport r =
      soak(knob.assets, knob.policy, knob.params, [&](const SoakSample&) { return ++calls; });
  EXPECT_GE(r.final.simulated_seconds, 40);
  EXPECT_LT(r.final.simulated_seconds, 40 + knob.params.eval.seconds + 1e-9);
  // The shipped knob policy reaches nearly every goal in a few seconds, pushed or not.
  EXPECT_GE(r.final.goals, 5);
  EXPECT_GE(r.final.successes, r.final.goals - 2);
  EXPECT_GT(r.final.pushes, 10);
  EXPECT_EQ(r.final.nan_resets, 0);
  // The start, one sample per 10 s passed, and the end.
  ASSERT_GE(r.samples.size(), 5u);
  EXPECT_EQ(r.samples.front().goals, 0);
  EXPECT_EQ(r.samples.front().measured, 1);
  for (size_t i = 1; i < r.samples.size(); ++i) {
    EXPECT_GT(r.samples[i].simulated_seconds, r.samples[i - 1].simulated_seconds);
    EXPECT_GE(r.samples[i].goals, r.samples[i - 1].goals);
    EXPECT_EQ(r.samples[i].measured, static_cast<long>(i) + 1);
  }
  EXPECT_EQ(r.samples.back().goals, r.final.goals);
  EXPECT_EQ(calls, static_cast<int>(r.samples.size()));

  const SoakReport again = soak(knob.assets, knob.policy, knob.params);
  EXPECT_EQ(again.state_hash, r.state_hash);
  EXPECT_EQ(again.final.successes, r.final.successes);
  knob.params.seed = 2;
  EXPECT_NE(soak(knob.assets, knob.policy, knob.params).state_hash, r.state_hash);
}

TEST(Soak, ADroppedBallIsPutBackAndTheRunGoesOn) {
  Shipped ball("ball");
  ball.params.seconds = 20;
  // Pushes hard enough to knock the ball out of the hand.
  ball.params.eval.perturb = {5.0, 0.5};
  const SoakReport r = soak(ball.assets, ball.policy, ball.params);
  // A second drop needs the ball put back after the first; every drop ends its goal.
  EXPECT_GE(r.final.drops, 2);
  EXPECT_GE(r.final.goals, r.final.drops);
  EXPECT_GE(r.final.simulated_seconds, 20);
  EXPECT_EQ(r.final.nan_resets, 0);
}

}  // namespace
}  // namespace fg
