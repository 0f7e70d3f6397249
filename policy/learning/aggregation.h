#pragma once
// Dataset aggregation (beyond the paper; Ross, Gordon and Bagnell 2011, "DAgger"): the learned
// k-NN policy (the student) runs episodes on random goals, and at the start of every cycle the
// online refinement search (the teacher) labels the state the student is in with its action.
// Each label joins the policy as a new state, so S grows where the policy actually goes instead
// of where value iteration's bootstrap put it (paper Alg. 1 only adds s' of its own optimised
// cycles). The first rounds execute the teacher's choice (its trajectories are the ones worth
// imitating); later rounds execute the student's, so the labels cover the student's mistakes.
// A state whose best labelled cycle still drops the ball keeps the drop penalty as its value,
// so V(s') in later searches steers away from it.
//
// All of a run's state is in AggregationRun, saved after every goal; each goal's seeds depend
// only on (seed, round, goal), so a killed run resumes exactly.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/assets.h"
#include "policy/acting/online_refinement.h"
#include "policy/formats/policy_file.h"
#include "policy/learning/learning_setup.h"
#include "policy/measuring/evaluation.h"

namespace fg {

/// Aggregation settings of a task ("aggregate" section).
struct AggregationParams {
  int rounds = 3;
  /// The first this many rounds execute the teacher's choice, the rest the student's.
  int teacher_rounds = 1;
  int goals_per_round = 40;
  /// An episode ends after this many cycles, a drop, or a goal held for the eval hold time.
  int max_cycles = 12;
  /// Goals closer than this to the start orientation (rad) are redrawn: they teach nothing.
  double min_goal_rotation = 0.4;
  /// The teacher's search budget per label.
  RefineParams teacher;
  /// Neighbours k of the aggregated policy and of the student (0: keep the base policy's).
  int k = 0;
  /// Goals one episode runs in a row without a reset, each from where the last one ended (as
  /// `eval --sequential`); 1 = every episode starts from the start state.
  int goals_per_episode = 1;
};

/// Reads the task's "aggregate" section; throws AssetError naming the file and field.
AggregationParams load_aggregation_params(const TaskConfig& task);

/// One labelled state.
struct AggregatedState {
  PolicyState feature;
  double value = 0;
  ActionVector action = ActionVector::Zero();
  /// The teacher's best cycle still dropped the ball (the value is then the drop penalty).
  bool doomed = false;
};

/// One episode, for the log.
struct AggregationRow {
  int round = 0;
  int goal = 0;
  int labels = 0;
  /// Every goal of the episode was reached (and held).
  bool reached = false;
  bool dropped = false;
  double seconds = 0;
};

/// The whole state of an aggregation run.
struct AggregationRun {
  std::string task;
  uint64_t seed = 1;
  uint64_t asset_hash = 0;
  int rounds = 1;
  int teacher_rounds = 1;
  int goals_per_round = 1;
  int goals_per_episode = 1;
  int round = 0;
  int next_goal = 0;
  std::vector<AggregatedState> states;
  std::vector<AggregationRow> log;
  bool finished() const { return round >= rounds; }
};

/// Runs the aggregation one goal at a time on top of a trained policy.
class Aggregator {
 public:
  /// Uses `threads` rollout workers for the teacher; assets and base must outlive this.
  /// The evaluation's tolerance, gamma, the controller and the teacher's setup come from
  /// `sections`, the task's sections as loaded with the assets.
  Aggregator(const Assets& assets, const TaskSections& sections, const PolicyFile& base,
             const AggregationParams& params, int threads);
  /// As above, reading the task file's sections first (callers with only the assets).
  Aggregator(const Assets& assets, const PolicyFile& base, const AggregationParams& params,
             int threads);

  /// A new run drawing its goals from `seed`.
  AggregationRun start(uint64_t seed) const;
  /// Runs the next episode (goals_per_episode goals) and adds its labels; no-op once finished.
  void step(AggregationRun& run);
  /// The base policy's states followed by the aggregated ones.
  PolicyFile policy(const AggregationRun& run) const;

 private:
  const Assets& assets_;
  ControllerParams controller_;
  const PolicyFile& base_;
  AggregationParams params_;
  EvalParams eval_;
  double gamma_;
  Refiner refiner_;
};

/// Writes the run atomically (exact doubles, so a resumed run continues bit for bit).
void save_aggregation_run(const std::string& path, const AggregationRun& run);
/// Reads a run saved by save_aggregation_run; throws AssetError naming the file and field.
AggregationRun load_aggregation_run(const std::string& path);
/// The per-goal log as CSV.
std::string aggregation_csv(const AggregationRun& run);

}  // namespace fg
