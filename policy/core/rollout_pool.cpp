#include "policy/core/rollout_pool.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "policy/cluster/cluster.h"

namespace fg {

RolloutPool::RolloutPool(const Assets& assets, int threads) {
  if (threads < 1) throw std::invalid_argument("--threads: expected at least 1");
  for (int i = 0; i < threads; ++i) {
    sims_.push_back(
        std::make_unique<Simulation>(assets.hand, assets.world, *assets.task, assets.start_pose()));
  }
  for (int i = 1; i < threads; ++i) workers_.emplace_back(&RolloutPool::worker_loop, this, i);
}

RolloutPool::~RolloutPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void RolloutPool::work(int slot) {
  // Candidates are handed out one at a time; which thread runs which does not matter.
  // A thread that wakes after the batch is done finds next_ >= total_ and touches nothing.
  for (;;) {
    size_t i;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= total_) return;
      i = next_++;
    }
    RolloutResult r;
    if (cancel_ && cancel_->load()) {
      r.objective = std::numeric_limits<double>::infinity();
    } else {
      r = run_cycle(*sims_[slot], *start_, *goal_, (*candidates_)[i], *settings_);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    (*results_)[i] = std::move(r);
    if (++finished_ == total_) done_.notify_all();
  }
}

void RolloutPool::worker_loop(int slot) {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || batch_ != seen; });
      if (stop_) return;
      seen = batch_;
    }
    work(slot);
  }
}

std::vector<RolloutResult> RolloutPool::evaluate(const SimSnapshot& start, const Goal& goal,
                                                 const std::vector<GaitPoses>& candidates,
                                                 const RolloutSettings& settings) {
  if (!distributed_ || cluster_size() == 1) return evaluate_here(start, goal, candidates, settings);
  // Each candidate's result depends on the candidate alone, so which rank runs it changes
  // nothing: the exchanged results are those of one process.
  const auto [first, last] = cluster_share(candidates.size());
  const std::vector<GaitPoses> mine(candidates.begin() + first, candidates.begin() + last);
  const std::vector<RolloutResult> here = evaluate_here(start, goal, mine, settings);
  std::vector<RolloutResult> results(candidates.size());
  std::copy(here.begin(), here.end(), results.begin() + first);
  cluster_exchange(results);
  return results;
}

std::vector<RolloutResult> RolloutPool::evaluate_here(const SimSnapshot& start, const Goal& goal,
                                                      const std::vector<GaitPoses>& candidates,
                                                      const RolloutSettings& settings) {
  std::vector<RolloutResult> results(candidates.size());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    start_ = &start;
    goal_ = &goal;
    candidates_ = &candidates;
    settings_ = &settings;
    results_ = &results;
    next_ = 0;
    finished_ = 0;
    total_ = candidates.size();
    ++batch_;
  }
  wake_.notify_all();
  work(0);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_ == total_; });
  }
  return results;
}

}  // namespace fg
