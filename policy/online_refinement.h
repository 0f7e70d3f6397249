#pragma once
// Online refinement of the learned policy (beyond the paper, which replays the interpolated
// action as is): at the start of every cycle a short CMA-ES runs from the episode's exact
// current state, started at the k-NN action Pi(s), scoring each candidate cycle with the same
// objective as training including the learned V(s') (paper §4.1), and the best action found is
// executed, unless the policy's action as is or a cycle that only cradles the object in the
// start pose is predicted to do better. Stored actions transfer poorly between neighbouring ball
// states; this closes that gap at a cost per cycle that the generation budget sets.

#include <cstdint>

#include "engine/assets.h"
#include "engine/episode.h"
#include "policy/learning_setup.h"
#include "policy/policy_file.h"
#include "policy/rollout_pool.h"

namespace fg {

/// The budget of the per-cycle search; generations = 0 turns refinement off.
struct RefineParams {
  int generations = 0;
  /// Candidates per generation (CMA-ES lambda).
  int lambda = 24;
  /// Step size of the search around the policy's action.
  double sigma = 0.1;
  /// Seeds the searches; the n-th cycle of a source uses a seed derived from it and n.
  uint64_t seed = 1;
};

/// Reads the task's optional "refine" section ({"generations", "lambda", "sigma"}); a task
/// without one is not refined. Throws AssetError naming the file and field.
RefineParams load_refine_params(const TaskConfig& task);

/// True when refinement is on.
inline bool refining(const RefineParams& p) { return p.generations > 0; }

/// An action source that refines `policy`'s action for each cycle with rollouts in `pool`
/// (policy, setup and pool must outlive it). The result depends on the seed and the state,
/// never on the number of threads.
ActionSource refined_action_source(const PolicyFile& policy, const LearningSetup& setup,
                                   const HandModel& hand, RolloutPool& pool,
                                   const RefineParams& params);

/// What refinement needs besides the policy: the task's learning setup and a rollout pool.
class Refiner {
 public:
  /// Reads the setup of `assets` (which must outlive this) and starts `threads` rollout threads.
  Refiner(const Assets& assets, int threads);
  /// A refined action source for `policy`; policy and this Refiner must outlive it.
  ActionSource source(const PolicyFile& policy, const RefineParams& params);

 private:
  const HandModel& hand_;
  LearningSetup setup_;
  RolloutPool pool_;
};

}  // namespace fg
