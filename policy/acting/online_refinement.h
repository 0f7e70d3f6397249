#pragma once
// Online refinement of the learned policy (beyond the paper, which replays the interpolated
// action as is): at the start of every cycle a short CMA-ES runs from the episode's exact
// current state, started at the k-NN action Pi(s), scoring each candidate cycle with the same
// objective as training including the learned V(s') (paper §4.1), and the best action found is
// executed, unless the policy's action as is or a cycle that only cradles the object in the
// start pose is predicted to do better. Stored actions transfer poorly between neighbouring ball
// states; this closes that gap at a cost per cycle that the generation budget sets.

#include <cstdint>
#include <functional>

#include "engine/assets.h"
#include "engine/episode.h"
#include "engine/json_reader.h"
#include "policy/core/rollout_pool.h"
#include "policy/formats/policy_file.h"
#include "policy/learning/learning_setup.h"

namespace fg {

/// Scoring a cycle over jittered copies of its start, so the chosen action holds near the
/// state and not only at it (the robustness that made Wang, Fleet and Hertzmann's 2009
/// controllers generalise; the k-NN applies a label to neighbours up to ~0.4 rad away). Each
/// candidate's objective is its mean over the exact start and `starts - 1` copies, each with
/// the goal turned by up to `goal_rotation` about a random axis and moved by up to
/// `goal_offset`, and the object's velocity and spin changed by Gaussian noise of these
/// deviations. The other rollout figures stay those of the exact start.
struct StartJitter {
  int starts = 1;
  /// rad; the knob's goal angle moves by up to this too.
  double goal_rotation = 0;
  /// m.
  double goal_offset = 0;
  /// m/s, per axis.
  double velocity = 0;
  /// rad/s, per axis.
  double spin = 0;
};

/// Reads {"starts", "goal_rotation", "goal_offset", "velocity", "spin"}; throws AssetError
/// naming the file and field.
StartJitter load_start_jitter(const JsonReader& r);

/// The budget of the per-cycle search; no generations and no neighbours turn refinement off.
struct RefineParams {
  int generations = 0;
  /// Candidates per generation (CMA-ES lambda).
  int lambda = 24;
  /// Step size of the search around the policy's action.
  double sigma = 0.1;
  /// Seeds the searches; the n-th cycle of a source uses a seed derived from it and n.
  uint64_t seed = 1;
  /// Pipelined planner budget: rollouts per simulated second of the cycle being executed
  /// (what a machine running that many fits in while a cycle plays in real time); 0 spends
  /// the whole search on every cycle.
  double rollouts_per_second = 0;
  /// Before the search, the stored actions of this many nearest states of S are tried as they
  /// are from the exact state: each was optimised for a state near this one, and simulating
  /// them picks one that works here (0: none).
  int neighbours = 0;
  /// Starts each candidate is scored over (1: the exact start only).
  StartJitter jitter;
};

/// Reads the task's optional "refine" section ({"generations", "lambda", "sigma", optional
/// "rollouts_per_second"}); a task without one is not refined. Throws AssetError naming the file
/// and field.
RefineParams load_refine_params(const TaskConfig& task);

/// True when refinement is on (a search, or neighbours to try).
inline bool refining(const RefineParams& p) { return p.generations > 0 || p.neighbours > 0; }

/// Which candidate a refined cycle chose.
enum class RefineChoice { kStored, kCradle, kNeighbour, kSearched };

/// Name of a choice ("stored", "cradle", "neighbour", "searched").
const char* refine_choice_name(RefineChoice c);

/// One refined cycle: what runs and what was predicted for it.
struct RefinedCycle {
  GaitPoses poses;
  /// Coefficients of the chosen action (for the cradle: the projection of its poses).
  ActionVector action = ActionVector::Zero();
  RefineChoice choice = RefineChoice::kStored;
  /// Predicted rollout of the chosen cycle.
  RolloutResult rollout;
  /// Predicted objective of the stored action as is.
  double stored_objective = 0;
  /// Rollouts spent (the stored action and the cradle included).
  int rollouts = 0;
};

/// Called with the best choice so far after the stored/cradle pair and after every search
/// generation; returning false ends the search with that choice.
using RefineProgress = std::function<bool(const RefinedCycle& best_so_far)>;

/// The seed of a source's n-th refined cycle.
uint64_t refine_cycle_seed(const RefineParams& params, uint64_t cycle);

/// Refines `policy`'s action at `start` for `goal` with `params.generations` generations of
/// CMA-ES from Pi(s) (the caller's thread plus the pool's). The stored action, the cradle and
/// the nearest states' own actions compete with the search; ties go to the earlier of stored,
/// cradle, neighbours, searched. Same seed, same
/// result, for any thread count.
RefinedCycle refine_cycle(RolloutPool& pool, const PolicyFile& policy, const LearningSetup& setup,
                          const HandModel& hand, const SimSnapshot& start, const Goal& goal,
                          const RefineParams& params, uint64_t seed,
                          const RefineProgress& progress = nullptr);

/// An action source that refines `policy`'s action for each cycle with rollouts in `pool`
/// (policy, setup and pool must outlive it). The result depends on the seed and the state,
/// never on the number of threads.
ActionSource refined_action_source(const PolicyFile& policy, const LearningSetup& setup,
                                   const HandModel& hand, RolloutPool& pool,
                                   const RefineParams& params);

/// What refinement needs besides the policy: the task's learning setup and a rollout pool.
class Refiner {
 public:
  /// Builds the setup from `assets` (which must outlive this) and `sections`, the task's sections
  /// as loaded with them, and starts `threads` rollout threads.
  Refiner(const Assets& assets, const TaskSections& sections, int threads);
  /// As above, reading the task file's sections first (callers with only the assets).
  Refiner(const Assets& assets, int threads);
  /// A refined action source for `policy`; policy and this Refiner must outlive it.
  ActionSource source(const PolicyFile& policy, const RefineParams& params);
  /// The learning setup refinement scores cycles with.
  const LearningSetup& setup() const { return setup_; }
  /// The rollout threads.
  RolloutPool& pool() { return pool_; }

 private:
  const HandModel& hand_;
  LearningSetup setup_;
  RolloutPool pool_;
};

}  // namespace fg
