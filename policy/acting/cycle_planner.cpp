#include "policy/acting/cycle_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "policy/acting/policy_controller.h"
#include "policy/core/policy_state.h"

namespace fg {

namespace {

// Largest difference between two states' body coordinates and velocities: the planner's
// prediction is only used when the cycle really starts where it was predicted to.
double snapshot_gap(const SimSnapshot& a, const SimSnapshot& b) {
  double gap = 0;
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    const BodyState& x = a.bodies[i];
    const BodyState& y = b.bodies[i];
    for (int k = 0; k < 3; ++k) {
      gap = std::max(gap, std::abs(x.position[k] - y.position[k]));
      gap = std::max(gap, std::abs(x.linear_velocity[k] - y.linear_velocity[k]));
      gap = std::max(gap, std::abs(x.angular_velocity[k] - y.angular_velocity[k]));
    }
    for (int k = 0; k < 4; ++k) gap = std::max(gap, std::abs(x.quaternion[k] - y.quaternion[k]));
  }
  for (size_t j = 0; j < a.targets.size(); ++j)
    gap = std::max(gap, std::abs(a.targets[j] - b.targets[j]));
  return gap;
}

bool same_goal(const Goal& a, const Goal& b) {
  return a.angle == b.angle && a.rotation.coeffs() == b.rotation.coeffs() && a.offset == b.offset;
}

// A prediction this close to the real state is the same state up to rounding (a restored
// snapshot renormalises quaternions); anything larger means the cycle went elsewhere.
constexpr double kPredictionTolerance = 1e-6;

}  // namespace

void PlannerStats::add_counts(const PlannerStats& other, int sign) {
  cycles += sign * other.cycles;
  planned += sign * other.planned;
  stored_better += sign * other.stored_better;
  fell_back += sign * other.fell_back;
  restarts += sign * other.restarts;
  rollouts += sign * other.rollouts;
}

struct CyclePlanner::Job {
  uint64_t id = 0;
  /// Index of the cycle being planned (its search seed).
  uint64_t cycle = 0;
  SimSnapshot cycle_start;
  GaitPoses poses;
  Goal goal;
  bool predicted = false;
  bool completes = false;
  SimSnapshot predicted_start;
  bool has_best = false;
  RefinedCycle best;
  bool done = false;
};

CyclePlanner::CyclePlanner(const Assets& assets, const PolicyFile& policy,
                           const LearningSetup& setup, const RefineParams& params,
                           double rollouts_per_second, PlannerClock clock, int threads)
    : assets_(assets),
      policy_(policy),
      setup_(setup),
      params_(params),
      rollouts_per_second_(rollouts_per_second),
      clock_(clock),
      pool_(assets, threads),
      predictor_(assets, assets.task->default_goal()) {
  pool_.set_cancel_flag(&cancel_);
  thread_ = std::thread([this] { thread_loop(); });
}

CyclePlanner::~CyclePlanner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    cancel_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

ActionSource CyclePlanner::source() {
  return [this](const Simulation& sim, const Goal& goal) { return next_poses(sim, goal); };
}

GaitPoses CyclePlanner::next_poses(const Simulation& sim, const Goal& goal) {
  const SimSnapshot now = sim.save();
  const GaitPoses stored = stored_poses(policy_, assets_.hand, sim, goal);
  std::unique_lock<std::mutex> lock(mutex_);
  ++stats_.cycles;
  GaitPoses chosen = stored;
  bool served = false;
  if (job_ && same_goal(job_->goal, goal)) {
    if (clock_ == PlannerClock::kBudgeted) {
      done_.wait(lock, [&] { return job_->done; });
    } else {
      cancel_ = true;  // hand over what is there; the search stops within a rollout
    }
    if (job_->predicted && job_->completes &&
        snapshot_gap(job_->predicted_start, now) <= kPredictionTolerance && job_->has_best) {
      served = true;
      const RefinedCycle& best = job_->best;
      stats_.planned_objective = best.rollout.objective;
      stats_.stored_objective = best.stored_objective;
      if (best.choice != RefineChoice::kStored && best.rollout.objective < best.stored_objective) {
        chosen = best.poses;
        ++stats_.planned;
      } else {
        ++stats_.stored_better;
      }
    }
  }
  if (!served) ++stats_.fell_back;
  // Plan the next cycle from where this one is predicted to end.
  cancel_ = true;
  job_ = std::make_unique<Job>();
  job_->id = ++next_id_;
  job_->cycle = cycle_++;
  job_->cycle_start = now;
  job_->poses = chosen;
  job_->goal = goal;
  lock.unlock();
  wake_.notify_all();
  return chosen;
}

void CyclePlanner::goal_changed(const Goal& goal) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!job_ || same_goal(job_->goal, goal)) return;
  auto restarted = std::make_unique<Job>();
  restarted->id = ++next_id_;
  restarted->cycle = job_->cycle;
  restarted->cycle_start = job_->cycle_start;
  restarted->poses = job_->poses;
  restarted->goal = goal;
  job_ = std::move(restarted);
  cancel_ = true;
  ++stats_.restarts;
  lock.unlock();
  wake_.notify_all();
}

PlannerStats CyclePlanner::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

bool CyclePlanner::predicted_start(SimSnapshot& out) const {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!job_) return false;
  if (clock_ == PlannerClock::kBudgeted) done_.wait(lock, [&] { return job_->done; });
  if (!job_->predicted || !job_->completes) return false;
  out = job_->predicted_start;
  return true;
}

void CyclePlanner::thread_loop() {
  uint64_t last = 0;
  for (;;) {
    uint64_t id;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || (job_ && job_->id != last); });
      if (quit_) return;
      id = last = job_->id;
      cancel_ = false;
    }
    run_job(id);
  }
}

void CyclePlanner::run_job(uint64_t id) {
  SimSnapshot start;
  GaitPoses poses;
  Goal goal;
  uint64_t cycle;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!job_ || job_->id != id) return;
    start = job_->cycle_start;
    poses = job_->poses;
    goal = job_->goal;
    cycle = job_->cycle;
    stats_.planning = true;
  }
  auto finish = [&] {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.planning = false;
    if (job_ && job_->id == id) job_->done = true;
    done_.notify_all();
  };

  // Predict the cycle's end by running it as the episode will: the same Episode loop, from
  // the same state, with the same poses.
  bool completed = false;
  int calls = 0;
  SimSnapshot end;
  predictor_.set_goal(goal);
  predictor_.set_action_source([&](const Simulation& s, const Goal&) {
    if (calls++ == 1) {
      completed = true;
      end = s.save();
    }
    return poses;
  });
  calls = 0;
  predictor_.restart_from(start);
  const ControllerParams& cp = setup_.rollout.controller;
  const int max_steps =
      static_cast<int>(std::ceil(3 * cp.max_phase_time / predictor_.sim().dt())) + 3;
  int steps = 0;
  while (!completed && steps < max_steps && !predictor_.stats().dropped) {
    if (predictor_.step() == StepStatus::kResetAfterNaN) break;
    ++steps;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!job_ || job_->id != id) {
      stats_.planning = false;
      return;
    }
    job_->predicted = true;
    job_->completes = completed;
    job_->predicted_start = end;
  }
  if (!completed) return finish();

  // The search budget: what this cycle's real-time duration buys at the given rate.
  RefineParams search = params_;
  if (clock_ == PlannerClock::kBudgeted && rollouts_per_second_ > 0) {
    const int budget =
        static_cast<int>(std::floor(rollouts_per_second_ * steps * predictor_.sim().dt()));
    const int first = 2 + params_.neighbours;  // stored, cradle and the neighbours' actions
    if (budget < first) return finish();
    search.generations = std::min(params_.generations, (budget - first) / params_.lambda);
  }
  const auto t0 = std::chrono::steady_clock::now();
  int counted = 0;
  const RefineProgress progress = [&](const RefinedCycle& best) {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.rollouts += best.rollouts - counted;
    counted = best.rollouts;
    if (!job_ || job_->id != id) return false;
    job_->best = best;
    job_->has_best = true;
    return !cancel_.load();
  };
  refine_cycle(pool_, policy_, setup_, assets_.hand, end, goal, search,
               refine_cycle_seed(params_, cycle), progress);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    search_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (search_seconds_ > 0) stats_.rollouts_per_second = stats_.rollouts / search_seconds_;
  }
  finish();
}

}  // namespace fg
