#include "policy/measuring/soak.h"

#include <random>

#include "engine/episode.h"
#include "policy/acting/policy_driver.h"
#include "policy/task_sections.h"

namespace fg {

SoakReport soak(const Assets& assets, const TaskSections& sections, const PolicyFile& policy,
                const SoakParams& params, const SoakMeasure& measure) {
  SoakReport report;
  std::mt19937_64 rng(params.seed);
  Goal goal = assets.task->sample_goal(rng);
  Episode episode(assets, goal, sections.controller);
  PolicyDriver driver(assets, sections, policy, params.refine, PlannerClock::kBudgeted,
                      params.threads);
  episode.set_action_source(driver.source());
  Perturber perturber(params.eval.perturb, goal_perturb_seed(params.eval, 0),
                      assets.task->config().object_radius);
  SoakSample& totals = report.final;
  auto sample = [&] {
    if (measure) totals.measured = measure(totals);
    report.samples.push_back(totals);
  };
  sample();
  report.state_hash = kStateHashBasis;
  double next_sample = params.sample_every;
  while (totals.simulated_seconds < params.seconds) {
    const GoalResult r = run_sequential_goal(episode, driver, perturber, goal, params.eval);
    totals.simulated_seconds += r.simulated_seconds;
    ++totals.goals;
    totals.successes += r.success;
    totals.already_met += r.met_at_start;
    totals.drops += r.dropped;
    totals.nan_resets += r.nan_resets;
    totals.pushes += r.pushes;
    report.state_hash = extend_state_hash(report.state_hash, r.state_hash);
    // A dropped object cannot be picked up again: the run goes on from the start state, as
    // the viewer's reset does.
    if (r.dropped) episode.reset();
    if (totals.simulated_seconds >= next_sample) {
      sample();
      while (next_sample <= totals.simulated_seconds) next_sample += params.sample_every;
    }
    goal = assets.task->sample_goal(rng);
  }
  if (report.samples.back().goals != totals.goals) sample();
  return report;
}

SoakReport soak(const Assets& assets, const PolicyFile& policy, const SoakParams& params,
                const SoakMeasure& measure) {
  return soak(assets, load_task_sections(assets.task->config()), policy, params, measure);
}

}  // namespace fg
