#pragma once
// Parallel rollouts (paper §4.6): a population of actions evaluated across worker threads,
// each owning its own Simulation restored from the same snapshot. Every candidate's result
// depends only on the candidate, so results are bitwise identical for any thread count.

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/assets.h"
#include "policy/core/rollout.h"

namespace fg {

/// A fixed set of worker threads with one Simulation each.
class RolloutPool {
 public:
  /// Starts `threads` workers (>= 1; the calling thread is one of them) for these assets.
  RolloutPool(const Assets& assets, int threads);
  ~RolloutPool();
  RolloutPool(const RolloutPool&) = delete;
  RolloutPool& operator=(const RolloutPool&) = delete;

  /// Runs one cycle per candidate from `start` and returns the results in candidate order.
  std::vector<RolloutResult> evaluate(const SimSnapshot& start, const Goal& goal,
                                      const std::vector<GaitPoses>& candidates,
                                      const RolloutSettings& settings);

  /// While `*flag` is true, candidates not yet started are skipped with an infinite objective
  /// (an anytime search that is told to stop wastes at most one rollout per thread); nullptr
  /// turns it off.
  void set_cancel_flag(const std::atomic<bool>* flag) { cancel_ = flag; }

  /// With `on`, each evaluate() splits its candidates over the ranks of the MPI job (each
  /// rank's share on its own threads) and exchanges the results: every rank of the job must
  /// then make the same evaluate() calls in the same order, from its main thread.
  void distribute_over_ranks(bool on) { distributed_ = on; }

  /// Number of threads evaluating (workers + caller).
  int threads() const { return static_cast<int>(sims_.size()); }
  /// The simulation of thread slot 0 (the caller's), e.g. to replay the best candidate.
  Simulation& simulation() { return *sims_[0]; }

 private:
  std::vector<RolloutResult> evaluate_here(const SimSnapshot& start, const Goal& goal,
                                           const std::vector<GaitPoses>& candidates,
                                           const RolloutSettings& settings);
  void worker_loop(int slot);
  void work(int slot);

  std::vector<std::unique_ptr<Simulation>> sims_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  // The current batch (valid while a batch runs).
  const SimSnapshot* start_ = nullptr;
  const Goal* goal_ = nullptr;
  const std::vector<GaitPoses>* candidates_ = nullptr;
  const RolloutSettings* settings_ = nullptr;
  std::vector<RolloutResult>* results_ = nullptr;
  size_t next_ = 0;
  size_t finished_ = 0;
  size_t total_ = 0;
  uint64_t batch_ = 0;
  bool stop_ = false;
  const std::atomic<bool>* cancel_ = nullptr;
  bool distributed_ = false;
};

}  // namespace fg
