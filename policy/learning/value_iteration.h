#pragma once
// Value iteration over a growing state set (paper Alg. 1, §4.1). For each state s: optimise
// a* with CMA-ES warm-started from the policy's own interpolated action, simulate to s',
// V(s) <- alpha (R + gamma V(s')) + (1 - alpha) V(s), Pi(s) = a*, and add s' when it is novel.
// Ball states whose optimised cycle drops the ball are removed. The release-phase block of
// each state's stored CMA-ES covariance is reset every sweep (the value function moved).
//
// All of a run's state is in TrainingRun, saved after every state, so a killed run resumes
// exactly: each state's CMA-ES seed depends only on (seed, sweep, index).

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/assets.h"
#include "policy/acting/knn_policy.h"
#include "policy/core/rollout_pool.h"
#include "policy/learning/learning_setup.h"

namespace fg {

/// Learning settings of a task ("learning" section).
struct LearningParams {
  double gamma = 0.9;
  double alpha = 0.5;
  /// s' joins S when its distance to every state is above this (paper: ISNOVEL).
  double novelty_threshold = 0.3;
  int max_states = 350;
  int bootstrap_states = 100;
  int sweeps = 3;
  /// CMA-ES generations per state while training.
  int generations = 20;
  /// Bootstrap poses: start pose moved this fraction toward a random natural pose, then settled.
  double pose_blend = 0.3;
  double settle_seconds = 0.3;
};

/// Reads the "learning" section of a task file.
LearningParams load_learning_params(const TaskConfig& task);

/// Alg. 1's update: target = R + gamma V(s'); a first visit takes the target, later visits
/// blend V <- alpha target + (1 - alpha) V.
double bellman_update(double old_value, bool visited, double reward, double next_value,
                      double gamma, double alpha);

/// One state of S with what has been learned about it.
struct TrainingEntry {
  SimSnapshot snapshot;
  Goal goal;
  PolicyState feature;
  bool visited = false;
  double value = 0;
  ActionVector action = ActionVector::Zero();
  /// The CMA-ES covariance of its last search, scaled to unit mean variance (empty: identity).
  Eigen::MatrixXd covariance;
};

/// One row of the learning curve (one optimised state).
struct CurveRow {
  int sweep = 0;
  int index = 0;
  int states = 0;
  double value = 0;
  double mean_value = 0;
  double objective = 0;
  double error_before = 0;
  double error_after = 0;
  int evaluations = 0;
  double seconds = 0;
};

/// The whole state of a training run.
struct TrainingRun {
  std::string task;
  uint64_t seed = 1;
  int sweeps = 1;
  uint64_t asset_hash = 0;
  std::vector<TrainingEntry> entries;
  int sweep = 0;
  /// Next entry to optimise in this sweep, and how many entries the sweep covers.
  int next = 0;
  int sweep_size = 0;
  std::vector<CurveRow> curve;
  bool finished() const { return sweep >= sweeps; }
};

/// Runs Algorithm 1 one state at a time.
class ValueIteration {
 public:
  /// Uses `threads` rollout workers; the assets and setup must outlive this object.
  ValueIteration(const Assets& assets, const LearningSetup& setup, const LearningParams& params,
                 int threads);

  /// A new run with `bootstrap` random states (pose and goal variation) drawn from `seed`.
  TrainingRun start(uint64_t seed, int bootstrap, int sweeps);
  /// Optimises the next state of the run and updates it; no-op once finished.
  void step(TrainingRun& run);
  /// The learned policy: every visited state with its value and action.
  KnnPolicy policy(const TrainingRun& run) const;
  /// Mean value of the visited states.
  static double mean_value(const TrainingRun& run);
  /// Splits each generation's candidates over the ranks of the MPI job (policy/cluster/cluster.h):
  /// every rank runs the same steps and gets the same results as one process.
  void distribute_over_ranks() { pool_.distribute_over_ranks(true); }

 private:
  const Assets& assets_;
  const LearningSetup& setup_;
  LearningParams params_;
  RolloutPool pool_;
};

/// Writes the run atomically (exact doubles, so a resumed run continues bit for bit).
void save_training_run(const std::string& path, const TrainingRun& run);
/// Reads a run saved by save_training_run; throws AssetError naming the file and field.
TrainingRun load_training_run(const std::string& path);
/// The learning curve as CSV (one row per optimised state).
std::string curve_csv(const TrainingRun& run);

}  // namespace fg
