#include "policy/learning/library_training.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <random>
#include <sstream>
#include <thread>

namespace fg {

namespace {

// A copy of `assets` whose task holds only within `tolerance` (rad): its controller's rotation
// tolerance (an angle task's tolerance) replaced, everything else the same.
std::shared_ptr<const Assets> with_hold(const Assets& assets, double tolerance) {
  TaskConfig config = assets.task->config();
  const char* field =
      assets.task->goal_kind() == GoalKind::kPose ? "goal_tolerance_rotation" : "goal_tolerance";
  config.document["controller"][field] = tolerance;
  auto copy = std::make_shared<Assets>();
  copy->directory = assets.directory;
  copy->hand = assets.hand;
  copy->world = assets.world;
  copy->poses = assets.poses;
  copy->task = make_task(std::move(config));
  return copy;
}

}  // namespace

LibraryTrainer::LibraryTrainer(const Assets& assets, const TaskSections& sections,
                               const PolicyFile& base, LibraryTrainingParams params,
                               RefineParams refine, int threads, uint64_t seed)
    : assets_(assets),
      sections_(sections),
      base_(base),
      params_(params),
      refine_(refine),
      threads_(threads),
      seed_(seed) {
  if (params_.tight_rounds > 0) tight_assets_ = with_hold(assets_, params_.tight_hold);
}

LibraryTrainer::LibraryTrainer(const Assets& assets, const PolicyFile& base,
                               LibraryTrainingParams params, RefineParams refine, int threads,
                               uint64_t seed)
    : LibraryTrainer(assets, load_task_sections(assets.task->config()), base, params, refine,
                     threads, seed) {}

std::string LibraryTrainer::stage_name(int stage) const {
  if (stage == 0) return "base";
  if (stage == 1) return "planner";
  if (stage < 2 + params_.rounds) return "round " + std::to_string(stage - 1);
  const int sequential = stage - 1 - params_.rounds;
  if (sequential <= params_.sequential_rounds)
    return "sequential round " + std::to_string(sequential);
  const int tight = sequential - params_.sequential_rounds;
  if (tight <= params_.tight_rounds) return "tight round " + std::to_string(tight);
  return "pushed round " + std::to_string(tight - params_.tight_rounds);
}

PolicyFile LibraryTrainer::start(const CycleLibraryParams& library) const {
  PolicyFile p = base_;
  p.library = CycleLibrary(library);
  return p;
}

LibraryStage LibraryTrainer::run_stage(int stage, PolicyFile& policy) const {
  const auto started = std::chrono::steady_clock::now();
  const int goal_count = stage == 0   ? params_.base_goals
                         : stage == 1 ? params_.planner_goals
                                      : params_.goals_per_round;
  // Each stage has its own goals (and pushes), from (seed, stage) alone.
  const uint64_t stage_seed = seed_ * 1000003ull + static_cast<uint64_t>(stage);
  std::mt19937_64 rng(stage_seed);
  std::vector<Goal> goals;
  for (int i = 0; i < goal_count; ++i) goals.push_back(assets_.task->sample_goal(rng));
  EvalParams eval = sections_.eval;
  // Training episodes never stay (policy/acting/policy_controller.h): a cycle that stays runs the
  // targets of the state it started from, which mean nothing from another state, so it is no
  // record to replay (measured: a library grown with stays did worse, README).
  CycleLibraryParams acting = policy.library.params();
  acting.stay_ratio = 0;
  acting.settle_speed = 0;
  acting.fallback_margin = params_.fallback_margin;
  acting.max_distance = params_.max_distance;
  policy.library.set_params(acting);
  // The base and planner stages run the base policy's k-NN actions (the planner refines them);
  // the rounds run the library grown so far.
  const PolicyFile& runner = stage <= 1 ? base_ : policy;
  const RefineParams refine = stage == 1 ? refine_ : RefineParams{};
  const bool sequential = stage >= 2 + params_.rounds;
  const int first_tight = 2 + params_.rounds + params_.sequential_rounds;
  const bool tight = stage >= first_tight && stage < first_tight + params_.tight_rounds;
  if (stage >= first_tight + params_.tight_rounds) {
    eval.perturb = {params_.push_rate, params_.push_impulse};
    eval.perturb_seed = stage_seed;
  }
  std::vector<std::vector<CycleRecord>> recorded;
  const std::vector<GoalResult> results =
      sequential
          ? run_sequences(tight ? *tight_assets_ : assets_, goals, runner, eval, recorded)
          : evaluate_goals(assets_, sections_, runner, goals, eval, threads_, refine, &recorded);
  LibraryStage s;
  s.name = stage_name(stage);
  s.goals = goal_count;
  const EvalSummary summary = summarize(results);
  s.success_rate_nontrivial = summary.success_rate_nontrivial;
  s.drops = summary.drops;
  for (const std::vector<CycleRecord>& goal : recorded) {
    for (const CycleRecord& c : goal) policy.library.add(c);
    s.records += static_cast<int>(goal.size());
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return s;
}

std::vector<GoalResult> LibraryTrainer::run_sequences(
    const Assets& assets, const std::vector<Goal>& goals, const PolicyFile& policy,
    const EvalParams& eval, std::vector<std::vector<CycleRecord>>& recorded) const {
  EvalParams p = eval;
  p.continue_after_failure = true;
  const size_t per = static_cast<size_t>(params_.goals_per_sequence);
  const size_t count = (goals.size() + per - 1) / per;
  std::vector<std::vector<GoalResult>> done(count);
  std::vector<std::vector<std::vector<CycleRecord>>> cycles(count);
  // Each sequence is one episode of its own: the results, in goal order, do not depend on
  // which thread ran which.
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t i; (i = next++) < count;) {
      const auto first = goals.begin() + static_cast<std::ptrdiff_t>(i * per);
      const auto last =
          goals.begin() + static_cast<std::ptrdiff_t>(std::min(goals.size(), (i + 1) * per));
      const std::vector<Goal> sequence(first, last);
      // Each sequence its own pushes (when the round pushes).
      EvalParams own = p;
      own.perturb_seed = p.perturb_seed * 1000003ull + i;
      done[i] = evaluate_sequential(assets, sections_, policy, sequence, own, 1, {}, &cycles[i]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads_; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  std::vector<GoalResult> results;
  recorded.clear();
  for (size_t i = 0; i < count; ++i) {
    for (GoalResult& r : done[i]) results.push_back(std::move(r));
    for (std::vector<CycleRecord>& c : cycles[i]) recorded.push_back(std::move(c));
  }
  return results;
}

std::string library_stages_csv(const std::vector<LibraryStage>& stages) {
  std::ostringstream os;
  os << "stage,goals,success_rate_nontrivial,drops,records,seconds\n";
  for (const LibraryStage& s : stages)
    os << s.name << "," << s.goals << "," << s.success_rate_nontrivial << "," << s.drops << ","
       << s.records << "," << s.seconds << "\n";
  return os.str();
}

}  // namespace fg
