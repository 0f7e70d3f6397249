#pragma once
// OPTIMIZE(s) of paper Alg. 1: CMA-ES over the 24 pose coefficients of one full cycle
// (phases are optimised together, §4.1), each generation evaluated in parallel.

#include <functional>
#include <string>

#include "engine/assets.h"
#include "policy/core/pose_basis.h"
#include "policy/core/rollout.h"
#include "policy/core/rollout_pool.h"
#include "policy/learning/cmaes.h"

namespace fg {

/// CMA-ES settings of a task ("optimizer" section) and the cold-start action.
struct OptimizerParams {
  int lambda = 60;
  double sigma = 0.1;
  int max_generations = 30;
  /// Stop when the best objective has not improved by this much for `stagnation_generations`.
  int stagnation_generations = 8;
  double tol_fun = 1e-4;
  /// Named poses whose projections form the start mean when no policy gives one.
  std::array<std::string, 3> initial_poses;
};

/// Reads the "optimizer" section of a task file.
OptimizerParams load_optimizer_params(const TaskConfig& task);

/// Result of optimising one cycle.
struct CycleOptimum {
  ActionVector action = ActionVector::Zero();
  RolloutResult rollout;
  int evaluations = 0;
  int generations = 0;
  StopReason stop = StopReason::kNone;
  /// CMA-ES's covariance when it stopped (the search shape, for a later warm start).
  Eigen::MatrixXd covariance;
};

/// Called after every generation with the best so far; returning false stops the search there
/// (an anytime search hands over what it has).
using GenerationCallback = std::function<bool(const CycleOptimum& best_so_far)>;

/// Scores candidate cycles: one result per candidate, in candidate order.
using CandidateScorer = std::function<std::vector<RolloutResult>(const std::vector<GaitPoses>&)>;

/// Runs CMA-ES from `mean0` (and `covariance0` when not empty) with each generation scored by
/// `score`. Deterministic when `score` is.
CycleOptimum optimize_cycle(const CandidateScorer& score, const PoseBasis& basis,
                            const HandModel& hand, const ActionVector& mean0,
                            const OptimizerParams& params, uint64_t seed,
                            const Eigen::MatrixXd& covariance0 = Eigen::MatrixXd(),
                            const GenerationCallback& after_generation = nullptr);

/// Runs CMA-ES from `mean0` (and `covariance0` when not empty) for the state `start` and goal.
/// Same seed, same answer, for any number of threads in `pool`.
CycleOptimum optimize_cycle(RolloutPool& pool, const PoseBasis& basis, const HandModel& hand,
                            const SimSnapshot& start, const Goal& goal, const ActionVector& mean0,
                            const OptimizerParams& params, const RolloutSettings& settings,
                            uint64_t seed, const Eigen::MatrixXd& covariance0 = Eigen::MatrixXd(),
                            const GenerationCallback& after_generation = nullptr);

}  // namespace fg
