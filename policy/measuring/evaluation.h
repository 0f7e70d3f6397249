#pragma once
// Measuring a policy on many goals (`fingergait eval`): success means the object is within the
// task's tolerance at the end of the episode (and the ball is still in the hand).

#include <cstdint>
#include <string>
#include <vector>

#include "engine/assets.h"
#include "engine/episode.h"
#include "engine/perturbation.h"
#include "policy/acting/cycle_library.h"
#include "policy/acting/cycle_planner.h"
#include "policy/acting/online_refinement.h"
#include "policy/acting/policy_driver.h"
#include "policy/formats/policy_file.h"

namespace fg {

/// Success thresholds and episode length ("eval" section of a task file).
struct EvalParams {
  double seconds = 10;
  double success_rotation = 0.05;
  double success_position = 0.01;
  /// Sequential mode: a goal counts as reached after this long inside the tolerance.
  double hold_seconds = 0.5;
  /// Random pushes on the object during every episode (none by default).
  PerturbParams perturb;
  /// Seed of the pushes; goal i's come from (perturb_seed, i).
  uint64_t perturb_seed = 1;
  /// Sequential mode: go on to the next goal after a failed one (a dropped ball is put back at
  /// the start) instead of ending the run.
  bool continue_after_failure = false;
};

/// Reads the "eval" section of a task file.
EvalParams load_eval_params(const TaskConfig& task);

/// Outcome of one goal.
struct GoalResult {
  Goal goal;
  bool success = false;
  bool dropped = false;
  /// The object was already within the success tolerance when the goal was set: a success
  /// then shows no skill.
  bool met_at_start = false;
  /// When the object last entered the tolerance (s from the goal's start), or -1.
  double time_to_goal = -1;
  int cycles = 0;
  /// The controller was holding (its hold tolerance met, paper §3) when the goal ended: a
  /// failure that holds stopped outside the success tolerance, one that does not was still
  /// moving the object.
  bool held_at_end = false;
  double final_rotation_error = 0;
  double final_position_error = 0;
  int nan_resets = 0;
  /// Simulated time the goal took (s).
  double simulated_seconds = 0;
  /// With refinement on: what the pipelined planner did during this goal.
  PlannerStats planner;
  /// snapshot_hash (engine/snapshot.h) of the simulation when this goal ended: a fingerprint
  /// of the physics, the same for any thread count.
  uint64_t state_hash = 0;
  /// Pushes the object received during this goal.
  int pushes = 0;
};

/// Summary over goals.
struct EvalSummary {
  double success_rate = 0;
  double median_time_to_goal = -1;
  double p90_time_to_goal = -1;
  double mean_cycles = 0;
  int drops = 0;
  /// The other failures, by where the controller was when the goal ended: holding outside the
  /// success tolerance (its hold tolerance is looser, or a push moved a held object), or still
  /// moving the object.
  int missed_holding = 0;
  int missed_moving = 0;
  /// Goals already met when they were set, and the success rate over the others (-1 when
  /// every goal was met at the start).
  int already_met = 0;
  double success_rate_nontrivial = -1;
  /// Sequential mode: goals reached in a row from the first.
  int consecutive_successes = 0;
  /// The most goals reached in a row anywhere in the list.
  int longest_streak = 0;
  /// Nearest-rank median and 90th percentile of the final rotation (rad) and position (m)
  /// errors over every goal, dropped ones included.
  double median_rotation_error = -1;
  double p90_rotation_error = -1;
  double median_position_error = -1;
  double p90_position_error = -1;
};

/// True when the state is within the task's success tolerance of the goal.
bool within_tolerance(const Task& task, const EvalParams& p, const ObjectState& s, const Goal& g);

/// Runs one fresh episode per goal, `threads` at a time; results in goal order and the same
/// for any thread count. With refinement on, goals run one at a time and the threads run the
/// pipelined planner's searches (budgeted: deterministic). In an MPI job the goals are split
/// over the ranks and every rank returns all the results, the same as one process's.
/// With `recorded`, also the cycles each goal ran and what they did, in goal order (kept out of
/// GoalResult, which MPI ranks exchange as bytes; in an MPI job only this rank's goals have them).
/// The episodes' controller and the planner's setup come from `sections`, the task's sections
/// as loaded with the assets.
std::vector<GoalResult> evaluate_goals(const Assets& assets, const TaskSections& sections,
                                       const PolicyFile& policy, const std::vector<Goal>& goals,
                                       const EvalParams& params, int threads,
                                       const RefineParams& refine = {},
                                       std::vector<std::vector<CycleRecord>>* recorded = nullptr);
/// As above, reading the task file's sections first (callers with only the assets).
std::vector<GoalResult> evaluate_goals(const Assets& assets, const PolicyFile& policy,
                                       const std::vector<Goal>& goals, const EvalParams& params,
                                       int threads, const RefineParams& refine = {},
                                       std::vector<std::vector<CycleRecord>>* recorded = nullptr);

/// The stream of pushes of goal `goal_index` (a sequence uses goal 0's throughout).
uint64_t goal_perturb_seed(const EvalParams& p, size_t goal_index);

/// Sets `goal` on a running episode and steps until it has been held for `hold_seconds`, the
/// object drops, or `seconds` pass; the figures (pushes, NaN resets, planner counts) are this
/// goal's own. The episode's action source must be `driver`'s (tapped by `recorder` when one is
/// given: the cycles that end during this goal are moved to `recorded`).
GoalResult run_sequential_goal(Episode& episode, PolicyDriver& driver, Perturber& perturber,
                               const Goal& goal, const EvalParams& p,
                               CycleRecorder* recorder = nullptr,
                               std::vector<CycleRecord>* recorded = nullptr);

/// Runs the goals one after another in one episode, moving to the next after `hold_seconds`
/// inside the tolerance; a goal not reached in `seconds` ends the run (unless
/// `continue_after_failure`).
/// With `recorded`, also each goal's cycles, as evaluate_goals.
/// The episode's controller and the planner's setup come from `sections`, as evaluate_goals.
std::vector<GoalResult> evaluate_sequential(
    const Assets& assets, const TaskSections& sections, const PolicyFile& policy,
    const std::vector<Goal>& goals, const EvalParams& params, int threads = 1,
    const RefineParams& refine = {}, std::vector<std::vector<CycleRecord>>* recorded = nullptr);
/// As above, reading the task file's sections first (callers with only the assets).
std::vector<GoalResult> evaluate_sequential(
    const Assets& assets, const PolicyFile& policy, const std::vector<Goal>& goals,
    const EvalParams& params, int threads = 1, const RefineParams& refine = {},
    std::vector<std::vector<CycleRecord>>* recorded = nullptr);

/// Success rate (over all goals and over those not met at the start), time-to-goal
/// percentiles over successes, final-error percentiles over all goals, mean cycles and drops.
EvalSummary summarize(const std::vector<GoalResult>& results);

/// One fingerprint of a whole evaluation: 64-bit FNV-1a over the goals' state_hash values in
/// goal order, each as 8 bytes least significant first.
uint64_t combined_state_hash(const std::vector<GoalResult>& results);
/// The FNV-1a offset basis combined_state_hash starts from.
constexpr uint64_t kStateHashBasis = kFnv1aOffsetBasis;
/// combined_state_hash one goal at a time: `h` (from kStateHashBasis) extended by one goal's.
uint64_t extend_state_hash(uint64_t h, uint64_t state_hash);

/// Reads a goals file: one JSON object per line, {"angle": a} (knob) or {"quat": [w,x,y,z],
/// "pos": [x,y,z]} (ball); each goal checked against the task's range. Throws AssetError
/// naming the file, line and field.
std::vector<Goal> load_goals_file(const std::string& path, const Task& task);

}  // namespace fg
