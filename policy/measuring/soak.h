#pragma once
// A long unattended run (`fingergait soak`, scripts/soak.sh): random goals one after another
// in one episode, with random pushes, for a fixed span of simulated time. A dropped object is
// put back at the start state and the run goes on, so an hour of simulation exercises the
// controller, the planner and ODE the way a demo left running does, and memory growth or a
// NaN shows up.

#include <cstdint>
#include <functional>
#include <vector>

#include "policy/measuring/evaluation.h"

namespace fg {

/// What a soak runs.
struct SoakParams {
  /// Simulated seconds in all; the goal running when they pass is finished.
  double seconds = 3600;
  /// Seed of the goals (the pushes use `eval.perturb_seed`).
  uint64_t seed = 1;
  /// Simulated seconds between samples.
  double sample_every = 60;
  EvalParams eval;
  RefineParams refine;
  int threads = 1;
};

/// Running totals at one moment of a soak.
struct SoakSample {
  double simulated_seconds = 0;
  int goals = 0;
  int successes = 0;
  int already_met = 0;
  int drops = 0;
  int nan_resets = 0;
  int pushes = 0;
  /// Whatever the `measure` callback of soak() returned (the CLI: resident memory in KiB).
  long measured = 0;
};

/// The outcome of a soak.
struct SoakReport {
  std::vector<SoakSample> samples;
  /// The totals at the end.
  SoakSample final;
  /// combined_state_hash over every goal: the same for the same seed.
  uint64_t state_hash = 0;
};

/// Called at each sample with the totals so far; returns the figure to record as `measured`.
using SoakMeasure = std::function<long(const SoakSample& totals)>;

/// Runs random goals of the task for `params.seconds` of simulated time. `measure` (may be
/// empty) is called at the start, every `sample_every` simulated seconds and at the end.
/// The episode's controller and the planner's setup come from `sections`, the task's sections
/// as loaded with the assets.
SoakReport soak(const Assets& assets, const TaskSections& sections, const PolicyFile& policy,
                const SoakParams& params, const SoakMeasure& measure = nullptr);
/// As above, reading the task file's sections first (callers with only the assets).
SoakReport soak(const Assets& assets, const PolicyFile& policy, const SoakParams& params,
                const SoakMeasure& measure = nullptr);

}  // namespace fg
