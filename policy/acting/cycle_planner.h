#pragma once
// The pipelined planner (beyond the paper; after MuJoCo MPC's planners, which run on their own
// threads while the physics loop reads the latest plan). While cycle k executes, a planner
// thread predicts where cycle k will end by simulating it ahead from its start (the simulation
// is deterministic) and refines the policy's action for cycle k+1 from that predicted state
// (refine_cycle: the stored action and the cradle, then CMA-ES generations). At the boundary
// the caller takes the plan when its predicted objective beats the stored action's; otherwise,
// or when no plan for this state is ready, the stored action runs and that is counted.
//
// Two budgets:
//  - budgeted (headless, deterministic): the search for cycle k+1 may spend
//    rollouts_per_second x (cycle k's simulated duration) rollouts, i.e. what a machine that
//    runs that many rollouts per second fits in while cycle k plays in real time; the caller
//    waits for exactly that much, so results are the same on every machine and thread count.
//    rollouts_per_second = 0 spends the whole search (the synchronous refinement, pipelined);
//  - wall clock (viewer): the search runs until the boundary and hands over the best so far;
//    the caller never waits.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

#include "engine/assets.h"
#include "engine/episode.h"
#include "policy/acting/online_refinement.h"
#include "policy/core/rollout_pool.h"
#include "policy/formats/policy_file.h"
#include "policy/learning/learning_setup.h"

namespace fg {

/// How the planner's search is paced.
enum class PlannerClock { kBudgeted, kWallClock };

/// What the planner has done so far.
struct PlannerStats {
  /// Cycle boundaries served.
  int cycles = 0;
  /// The plan ran (it beat the stored action's prediction).
  int planned = 0;
  /// A plan was ready but predicted no better than the stored action, which ran.
  int stored_better = 0;
  /// No plan for this state was ready (late, or the state or goal was not the predicted one):
  /// the stored action ran.
  int fell_back = 0;
  /// Plans restarted because the goal changed mid-plan.
  int restarts = 0;
  /// A plan is being searched now.
  bool planning = false;
  /// Rollouts the planner has run, and its rate while searching (per wall second).
  long rollouts = 0;
  double rollouts_per_second = 0;
  /// Predicted objectives of the last plan handed over and of the stored action there.
  double planned_objective = 0;
  double stored_objective = 0;

  /// Adds (or, with sign -1, takes away) another's counters: cycles, planned, stored_better,
  /// fell_back, restarts and rollouts. The rest is left as it is.
  void add_counts(const PlannerStats& other, int sign = 1);
};

/// A planner thread (plus threads - 1 rollout workers) serving one episode's cycles.
class CyclePlanner {
 public:
  /// `params` is the search (seeded per cycle as refine_cycle_seed(params, n)); assets, policy
  /// and setup must outlive the planner.
  CyclePlanner(const Assets& assets, const PolicyFile& policy, const LearningSetup& setup,
               const RefineParams& params, double rollouts_per_second, PlannerClock clock,
               int threads);
  ~CyclePlanner();
  CyclePlanner(const CyclePlanner&) = delete;
  CyclePlanner& operator=(const CyclePlanner&) = delete;

  /// The action source for an Episode: returns this cycle's poses and starts planning the next.
  ActionSource source();
  /// The goal changed mid-cycle: predict and plan again for the new goal.
  void goal_changed(const Goal& goal);
  /// A snapshot of the counters.
  PlannerStats stats() const;
  /// The predicted start of the cycle being planned, and whether one exists (for tests).
  bool predicted_start(SimSnapshot& out) const;

 private:
  struct Job;
  GaitPoses next_poses(const Simulation& sim, const Goal& goal);
  void thread_loop();
  void run_job(uint64_t id);

  const Assets& assets_;
  const PolicyFile& policy_;
  const LearningSetup& setup_;
  RefineParams params_;
  double rollouts_per_second_;
  PlannerClock clock_;
  RolloutPool pool_;
  Episode predictor_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  mutable std::condition_variable done_;
  std::unique_ptr<Job> job_;
  uint64_t next_id_ = 0;
  uint64_t cycle_ = 0;
  std::atomic<bool> cancel_{false};
  bool quit_ = false;
  PlannerStats stats_;
  double search_seconds_ = 0;
  std::thread thread_;
};

}  // namespace fg
