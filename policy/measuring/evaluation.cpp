#include "policy/measuring/evaluation.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <memory>
#include <thread>

#include "engine/asset_error.h"
#include "engine/episode.h"
#include "engine/json_reader.h"
#include "engine/snapshot.h"
#include "policy/acting/policy_controller.h"
#include "policy/acting/policy_driver.h"
#include "policy/cluster/cluster.h"
#include "policy/task_sections.h"

namespace fg {

EvalParams load_eval_params(const TaskConfig& task) {
  const JsonReader root(task.document, task.source_file);
  const JsonReader e = root.at("eval");
  EvalParams p;
  p.seconds = e.at("seconds").number_in(0.017, 3600);
  p.success_rotation = e.at("success_rotation").number_in(1e-6, M_PI);
  p.success_position = e.at("success_position").number_in(1e-6, 1);
  p.hold_seconds = e.at("hold_seconds").number_in(0, 60);
  return p;
}

bool within_tolerance(const Task& task, const EvalParams& p, const ObjectState& s, const Goal& g) {
  return task.rotation_error(s, g) <= p.success_rotation &&
         task.position_error(s, g) <= p.success_position;
}

uint64_t goal_perturb_seed(const EvalParams& p, size_t goal_index) {
  return p.perturb_seed * 0x9E3779B97F4A7C15ull + goal_index;
}

namespace {

GoalResult run_goal(const Assets& assets, const TaskSections& sections, const ActionSource& source,
                    const Goal& goal, const EvalParams& p, uint64_t perturb_seed,
                    std::vector<CycleRecord>* recorded) {
  Episode episode(assets, goal, sections.controller);
  Perturber perturber(p.perturb, perturb_seed, assets.task->config().object_radius);
  CycleRecorder recorder;
  episode.set_action_source(recorded ? recorder.tap(source) : source);
  const Task& task = *assets.task;
  GoalResult r;
  r.goal = goal;
  r.met_at_start = within_tolerance(task, p, episode.sim().object_state(), goal);
  const int steps = static_cast<int>(std::lround(p.seconds / episode.sim().dt()));
  bool inside = false;
  // A dropped ball stays dropped: the episode's outcome is known.
  for (int i = 0; i < steps && !episode.stats().dropped; ++i) {
    // A cycle that was pushed did not do what its poses do: it is no record.
    if (perturber.before_step(episode.sim())) recorder.abandon();
    episode.step();
    recorder.after_step(episode);
    const bool now = within_tolerance(task, p, episode.sim().object_state(), goal);
    if (now && !inside) r.time_to_goal = episode.sim().time();
    inside = now;
  }
  const ObjectState s = episode.sim().object_state();
  r.dropped = episode.stats().dropped;
  recorder.finish(episode);
  if (recorded) *recorded = std::move(recorder.records());
  r.success = inside && !r.dropped;
  if (!r.success) r.time_to_goal = -1;
  r.cycles = episode.controller().cycles;
  r.held_at_end = episode.controller().holding;
  r.final_rotation_error = task.rotation_error(s, goal);
  r.final_position_error = task.position_error(s, goal);
  r.nan_resets = episode.sim().warnings().nan_resets;
  r.simulated_seconds = episode.sim().time();
  r.state_hash = snapshot_hash(episode.sim().save());
  r.pushes = perturber.pushes();
  return r;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  // Nearest-rank percentile.
  const size_t rank = static_cast<size_t>(std::ceil(q * v.size()));
  return v[std::max<size_t>(rank, 1) - 1];
}

}  // namespace

std::vector<GoalResult> evaluate_goals(const Assets& assets, const TaskSections& sections,
                                       const PolicyFile& policy, const std::vector<Goal>& goals,
                                       const EvalParams& params, int threads,
                                       const RefineParams& refine,
                                       std::vector<std::vector<CycleRecord>>* recorded) {
  std::vector<GoalResult> results(goals.size());
  if (recorded) recorded->assign(goals.size(), {});
  const auto goal_records = [recorded](size_t i) { return recorded ? &(*recorded)[i] : nullptr; };
  // In an MPI job each rank runs its share of the goals, then all exchange: a goal's result
  // depends on its index alone, so the results are those of one process.
  const auto [first, last] = cluster_share(goals.size());
  if (refining(refine)) {
    for (size_t i = first; i < last; ++i) {
      // Each goal's searches are seeded by its index, so a goal's result does not depend on
      // which goals ran before it.
      RefineParams goal_refine = refine;
      goal_refine.seed = refine.seed + i;
      PolicyDriver driver(assets, sections, policy, goal_refine, PlannerClock::kBudgeted, threads);
      results[i] = run_goal(assets, sections, driver.source(), goals[i], params,
                            goal_perturb_seed(params, i), goal_records(i));
      results[i].planner = driver.planner()->stats();
    }
  } else {
    const ActionSource source = policy_action_source(policy, assets.hand);
    std::atomic<size_t> next{first};
    auto work = [&, last = last] {
      for (size_t i; (i = next++) < last;)
        results[i] = run_goal(assets, sections, source, goals[i], params,
                              goal_perturb_seed(params, i), goal_records(i));
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
  }
  cluster_exchange(results);
  return results;
}

std::vector<GoalResult> evaluate_goals(const Assets& assets, const PolicyFile& policy,
                                       const std::vector<Goal>& goals, const EvalParams& params,
                                       int threads, const RefineParams& refine,
                                       std::vector<std::vector<CycleRecord>>* recorded) {
  return evaluate_goals(assets, load_task_sections(assets.task->config()), policy, goals, params,
                        threads, refine, recorded);
}

GoalResult run_sequential_goal(Episode& episode, PolicyDriver& driver, Perturber& perturber,
                               const Goal& goal, const EvalParams& p, CycleRecorder* recorder,
                               std::vector<CycleRecord>* recorded) {
  const Task& task = episode.task();
  const int pushes_before = perturber.pushes();
  const int nan_resets_before = episode.sim().warnings().nan_resets;
  const PlannerStats planner_before = driver.planner() ? driver.planner()->stats() : PlannerStats{};
  episode.set_goal(goal);
  driver.goal_changed(goal);
  GoalResult r;
  r.goal = goal;
  r.met_at_start = within_tolerance(task, p, episode.sim().object_state(), goal);
  const double start = episode.sim().time();
  const int cycles_before = episode.controller().cycles;
  double inside_since = -1;
  const int steps = static_cast<int>(std::lround(p.seconds / episode.sim().dt()));
  for (int i = 0; i < steps && !episode.stats().dropped; ++i) {
    if (perturber.before_step(episode.sim()) && recorder) recorder->abandon();
    episode.step();
    if (recorder) recorder->after_step(episode);
    if (within_tolerance(task, p, episode.sim().object_state(), goal)) {
      if (inside_since < 0) inside_since = episode.sim().time();
      if (episode.sim().time() - inside_since >= p.hold_seconds - 1e-9) {
        r.success = true;
        break;
      }
    } else {
      inside_since = -1;
    }
  }
  const ObjectState s = episode.sim().object_state();
  r.dropped = episode.stats().dropped;
  r.success = r.success && !r.dropped;
  r.time_to_goal = r.success ? inside_since - start : -1;
  if (recorder) {
    if (r.dropped) recorder->finish(episode);
    if (recorded) *recorded = std::move(recorder->records());
    recorder->records().clear();
  }
  r.cycles = episode.controller().cycles - cycles_before;
  r.held_at_end = episode.controller().holding;
  r.final_rotation_error = task.rotation_error(s, goal);
  r.final_position_error = task.position_error(s, goal);
  r.nan_resets = episode.sim().warnings().nan_resets - nan_resets_before;
  r.simulated_seconds = episode.sim().time() - start;
  r.state_hash = snapshot_hash(episode.sim().save());
  r.pushes = perturber.pushes() - pushes_before;
  if (driver.planner()) {
    r.planner = driver.planner()->stats();
    r.planner.add_counts(planner_before, -1);
  }
  return r;
}

std::vector<GoalResult> evaluate_sequential(const Assets& assets, const TaskSections& sections,
                                            const PolicyFile& policy,
                                            const std::vector<Goal>& goals, const EvalParams& p,
                                            int threads, const RefineParams& refine,
                                            std::vector<std::vector<CycleRecord>>* recorded) {
  std::vector<GoalResult> results;
  if (recorded) recorded->clear();
  if (goals.empty()) return results;
  Episode episode(assets, goals[0], sections.controller);
  PolicyDriver driver(assets, sections, policy, refine, PlannerClock::kBudgeted, threads);
  CycleRecorder recorder;
  episode.set_action_source(recorded ? recorder.tap(driver.source()) : driver.source());
  // One stream of pushes over the whole sequence, as a user's hand would give them.
  Perturber perturber(p.perturb, goal_perturb_seed(p, 0), assets.task->config().object_radius);
  bool put_back = false;
  for (const Goal& goal : goals) {
    // A dropped ball goes back to the start, its first cycle chosen for the goal it now has.
    if (put_back) {
      episode.set_goal(goal);
      episode.reset();
      put_back = false;
    }
    std::vector<CycleRecord> cycles;
    results.push_back(run_sequential_goal(episode, driver, perturber, goal, p,
                                          recorded ? &recorder : nullptr, &cycles));
    if (recorded) recorded->push_back(std::move(cycles));
    if (results.back().success) continue;
    if (!p.continue_after_failure) break;
    // A missed goal is left where it is.
    put_back = results.back().dropped;
  }
  return results;
}

std::vector<GoalResult> evaluate_sequential(const Assets& assets, const PolicyFile& policy,
                                            const std::vector<Goal>& goals, const EvalParams& p,
                                            int threads, const RefineParams& refine,
                                            std::vector<std::vector<CycleRecord>>* recorded) {
  return evaluate_sequential(assets, load_task_sections(assets.task->config()), policy, goals, p,
                             threads, refine, recorded);
}

EvalSummary summarize(const std::vector<GoalResult>& results) {
  EvalSummary s;
  if (results.empty()) return s;
  std::vector<double> times;
  std::vector<double> rotation_errors;
  std::vector<double> position_errors;
  double cycles = 0;
  bool streak = true;
  int run = 0;
  int nontrivial_successes = 0;
  for (const GoalResult& r : results) {
    if (r.success) times.push_back(r.time_to_goal);
    rotation_errors.push_back(r.final_rotation_error);
    position_errors.push_back(r.final_position_error);
    s.already_met += r.met_at_start ? 1 : 0;
    nontrivial_successes += r.success && !r.met_at_start ? 1 : 0;
    cycles += r.cycles;
    s.drops += r.dropped ? 1 : 0;
    if (!r.success && !r.dropped) ++(r.held_at_end ? s.missed_holding : s.missed_moving);
    streak = streak && r.success;
    if (streak) ++s.consecutive_successes;
    run = r.success ? run + 1 : 0;
    s.longest_streak = std::max(s.longest_streak, run);
  }
  s.success_rate = static_cast<double>(times.size()) / results.size();
  const int nontrivial = static_cast<int>(results.size()) - s.already_met;
  if (nontrivial > 0)
    s.success_rate_nontrivial = static_cast<double>(nontrivial_successes) / nontrivial;
  s.median_time_to_goal = percentile(times, 0.5);
  s.p90_time_to_goal = percentile(times, 0.9);
  s.median_rotation_error = percentile(rotation_errors, 0.5);
  s.p90_rotation_error = percentile(rotation_errors, 0.9);
  s.median_position_error = percentile(position_errors, 0.5);
  s.p90_position_error = percentile(position_errors, 0.9);
  s.mean_cycles = cycles / results.size();
  return s;
}

uint64_t extend_state_hash(uint64_t h, uint64_t state_hash) {
  // FNV-1a, as snapshot_hash.
  for (int byte = 0; byte < 8; ++byte) {
    h ^= (state_hash >> (8 * byte)) & 0xffu;
    h *= kFnv1aPrime;
  }
  return h;
}

uint64_t combined_state_hash(const std::vector<GoalResult>& results) {
  uint64_t h = kStateHashBasis;
  for (const GoalResult& r : results) h = extend_state_hash(h, r.state_hash);
  return h;
}

std::vector<Goal> load_goals_file(const std::string& path, const Task& task) {
  std::ifstream in(path);
  if (!in) throw AssetError(path, "", "cannot open file");
  std::vector<Goal> goals;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(number);
    nlohmann::json doc;
    try {
      doc = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      throw AssetError(where, "", std::string("invalid JSON: ") + e.what());
    }
    const JsonReader r(doc, where);
    const Goal g = task.goal_from_json(r);
    try {
      task.check_goal(g);
    } catch (const std::invalid_argument& e) {
      throw AssetError(where, "", e.what());
    }
    goals.push_back(g);
  }
  if (goals.empty()) throw AssetError(path, "", "expected at least one goal");
  return goals;
}

}  // namespace fg
