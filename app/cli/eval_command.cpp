#include "app/cli/eval_command.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <thread>

#include "app/cli/cli_util.h"
#include "app/cli/policy_option.h"
#include "engine/assets.h"
#include "policy/measuring/evaluation.h"

namespace fg::cli {

namespace {

struct EvalOptions {
  std::string task = default_task_name();
  std::string policy;
  int goals = 0;
  std::optional<uint64_t> seed;
  double min_goal_rotation = 0;
  std::optional<double> success_rotation;
  std::optional<double> success_position;
  std::string goals_file;
  double seconds = 0;
  bool sequential = false;
  bool keep_going = false;
  int threads = 0;
  bool json = false;
  std::string assets;
  RefineOptions refine;
  bool perturb = false;
  std::optional<double> perturb_rate;
  std::optional<double> perturb_impulse;
};

// Draws at most this many goals for one that is --min-goal-rotation from the start.
constexpr int kMaxGoalDraws = 100000;

// A random goal at least o.min_goal_rotation from the object's start (rotation or angle).
Goal sample_far_goal(const Task& task, std::mt19937_64& rng, const EvalOptions& o) {
  for (int i = 0; i < kMaxGoalDraws; ++i) {
    const Goal g = task.sample_goal(rng);
    if (task.rotation_error(ObjectState{}, g) >= o.min_goal_rotation) return g;
  }
  throw std::invalid_argument("--min-goal-rotation " + std::to_string(o.min_goal_rotation) +
                              ": no goal of the task's range is that far from the start");
}

// Prints the outcome, or with `report_out` stores the `--json` report there instead.
int evaluate(const EvalOptions& o, nlohmann::json* report_out = nullptr) {
  const CliAssets loaded = load_cli_assets(o.assets, o.task);
  const Assets& assets = loaded.assets;
  const TaskSections& sections = loaded.sections;
  const PolicyFile policy = load_policy_or_shipped(o.policy, assets, sections);
  EvalParams params = sections.eval;
  if (o.seconds > 0) params.seconds = o.seconds;
  if (o.success_rotation) params.success_rotation = *o.success_rotation;
  if (o.success_position) params.success_position = *o.success_position;
  params.continue_after_failure = o.keep_going;
  const bool perturbing = o.perturb || o.perturb_rate || o.perturb_impulse;
  if (perturbing) {
    params.perturb = sections.perturb;
    if (o.perturb_rate) params.perturb.rate = *o.perturb_rate;
    if (o.perturb_impulse) params.perturb.impulse = *o.perturb_impulse;
    if (params.perturb.rate <= 0 || params.perturb.impulse <= 0)
      throw std::invalid_argument(
          "--perturb: the task has no \"perturb\" section with a positive rate and impulse; "
          "give --perturb-rate and --perturb-impulse");
    params.perturb_seed = o.seed.value_or(1);
  }
  std::vector<Goal> goals;
  if (!o.goals_file.empty()) {
    goals = load_goals_file(o.goals_file, *assets.task);
  } else {
    std::mt19937_64 rng(o.seed.value_or(1));
    for (int i = 0; i < o.goals; ++i) goals.push_back(sample_far_goal(*assets.task, rng, o));
  }
  const int threads = resolve_threads(o.threads);
  const RefineParams refine = resolve_refine(o.refine, sections.refine);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<GoalResult> results =
      o.sequential ? evaluate_sequential(assets, sections, policy, goals, params, threads, refine)
                   : evaluate_goals(assets, sections, policy, goals, params, threads, refine);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const EvalSummary s = summarize(results);

  nlohmann::json per_goal = nlohmann::json::array();
  for (const GoalResult& r : results) {
    per_goal.push_back({{"goal", assets.task->goal_json(r.goal)},
                        {"success", r.success},
                        {"time_to_goal", r.time_to_goal},
                        {"cycles", r.cycles},
                        {"dropped", r.dropped},
                        {"held_at_end", r.held_at_end},
                        {"met_at_start", r.met_at_start},
                        {"rotation_error", r.final_rotation_error},
                        {"position_error", r.final_position_error},
                        {"nan_resets", r.nan_resets},
                        {"state_hash", hash_hex(r.state_hash)}});
    if (perturbing) per_goal.back()["pushes"] = r.pushes;
  }
  nlohmann::json summary = {{"goals", results.size()},
                            {"success_rate", s.success_rate},
                            {"median_time_to_goal", s.median_time_to_goal},
                            {"p90_time_to_goal", s.p90_time_to_goal},
                            {"median_rotation_error", s.median_rotation_error},
                            {"p90_rotation_error", s.p90_rotation_error},
                            {"median_position_error", s.median_position_error},
                            {"p90_position_error", s.p90_position_error},
                            {"mean_cycles", s.mean_cycles},
                            {"drops", s.drops},
                            {"missed_holding", s.missed_holding},
                            {"missed_moving", s.missed_moving},
                            {"already_met", s.already_met},
                            {"success_rate_nontrivial", s.success_rate_nontrivial},
                            {"episode_seconds", params.seconds},
                            {"success_rotation", params.success_rotation},
                            {"success_position", params.success_position},
                            {"wall_seconds", wall},
                            {"episodes_per_second", results.size() / std::max(wall, 1e-9)},
                            {"state_hash", hash_hex(combined_state_hash(results))}};
  if (o.sequential) {
    summary["consecutive_successes"] = s.consecutive_successes;
    summary["longest_streak"] = s.longest_streak;
  }
  if (perturbing) {
    int pushes = 0;
    for (const GoalResult& r : results) pushes += r.pushes;
    summary["pushes"] = pushes;
    summary["perturb"] = {{"rate", params.perturb.rate}, {"impulse", params.perturb.impulse}};
  }
  if (refining(refine)) {
    summary["refine"] = refine_json(refine);
    PlannerStats total;
    for (const GoalResult& r : results) total.add_counts(r.planner);
    summary["planner"] = planner_json(total);
    double simulated = 0;
    for (const GoalResult& r : results) simulated += r.simulated_seconds;
    summary["simulated_seconds"] = simulated;
    summary["wall_per_simulated_second"] = wall / std::max(simulated, 1e-9);
  }
  nlohmann::json report = {
      {"task", assets.task->name()}, {"goals", per_goal}, {"summary", summary}};
  if (report_out) {
    *report_out = std::move(report);
    return 0;
  }
  if (o.json) {
    std::cout << report.dump() << "\n";
    return 0;
  }
  std::cout << assets.task->name() << ": " << s.success_rate * 100 << "% of " << results.size()
            << " goals reached (" << s.already_met << " met at the start; "
            << s.success_rate_nontrivial * 100 << "% of the others)"
            << (o.sequential
                    ? " in sequence (" + std::to_string(s.consecutive_successes) + " in a row" +
                          (o.keep_going ? ", longest streak " + std::to_string(s.longest_streak)
                                        : std::string()) +
                          ")"
                    : "")
            << ", median time to goal " << s.median_time_to_goal << " s (p90 " << s.p90_time_to_goal
            << " s), final error median " << s.median_rotation_error << " rad / "
            << s.median_position_error * 1e3 << " mm (p90 " << s.p90_rotation_error << " rad / "
            << s.p90_position_error * 1e3 << " mm), " << s.mean_cycles << " cycles per goal, "
            << s.drops << " drops, " << s.missed_holding << " misses holding, "
            << s.missed_moving << " still moving; " << wall << " s wall\n";
  return 0;
}

// Declares `eval` and its options on `app`, filled into `opts`; `parsed` runs once they check.
void define_eval_command(CLI::App& app, const std::shared_ptr<EvalOptions>& opts,
                         std::function<void()> parsed) {
  CLI::App* cmd = app.add_subcommand("eval", "Measure a policy on many goals");
  cmd->add_option("--task", opts->task, "Task")->capture_default_str();
  cmd->add_option("--policy", opts->policy, "Policy file (default: the task's shipped policy)");
  auto* goals =
      cmd->add_option("--goals", opts->goals, "Number of random goals")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opts->seed, "Seed of the random goals")->needs(goals);
  cmd->add_option("--min-goal-rotation", opts->min_goal_rotation,
                  "Draw random goals again until they are at least this far (rad) from the "
                  "object's start")
      ->check(CLI::Range(0.0, M_PI))
      ->needs(goals);
  auto* file =
      cmd->add_option("--goals-file", opts->goals_file, "One JSON goal per line")->excludes(goals);
  cmd->add_option("--seconds", opts->seconds, "Simulated seconds per goal (default: the task's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--success-rotation", opts->success_rotation,
                  "Success tolerance in rad (default: the task's \"eval\" section); the hand still "
                  "holds at the controller's own tolerance")
      ->check(CLI::Range(1e-6, M_PI));
  cmd->add_option("--success-position", opts->success_position,
                  "Success tolerance in m (default: the task's \"eval\" section)")
      ->check(CLI::Range(1e-6, 1.0));
  auto* sequential =
      cmd->add_flag("--sequential", opts->sequential, "Next goal on success without resetting");
  cmd->add_flag("--keep-going", opts->keep_going,
                "In a sequence, go on after a missed goal (a dropped object starts again from the "
                "start pose) instead of stopping")
      ->needs(sequential);
  add_threads_option(*cmd, opts->threads, "Episodes in parallel (default: all cores)");
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  add_refine_options(*cmd, opts->refine);
  cmd->add_option("--assets", opts->assets, "Assets folder; default: the shipped one");
  cmd->add_flag("--perturb", opts->perturb,
                "Push the object at random times (the task's \"perturb\" section)");
  cmd->add_option("--perturb-rate", opts->perturb_rate,
                  "Mean pushes per simulated second (implies --perturb)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--perturb-impulse", opts->perturb_impulse,
                  "Size of each push in N*s (implies --perturb)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->callback([goals, file, parsed = std::move(parsed)] {
    if (goals->count() == 0 && file->count() == 0)
      throw CLI::ValidationError("eval", "give --goals N or --goals-file FILE");
    parsed();
  });
}

}  // namespace

void add_eval_command(CLI::App& app, std::function<int()>& action) {
  auto opts = std::make_shared<EvalOptions>();
  define_eval_command(app, opts, [opts, &action] { action = [opts] { return evaluate(*opts); }; });
}

std::function<nlohmann::json()> parse_eval_arguments(const std::vector<std::string>& args) {
  CLI::App app;
  app.require_subcommand(1);
  auto opts = std::make_shared<EvalOptions>();
  define_eval_command(app, opts, [] {});
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses from the back
  reversed.push_back("eval");
  app.parse(reversed);
  return [opts] {
    nlohmann::json report;
    evaluate(*opts, &report);
    return report;
  };
}

}  // namespace fg::cli
