#include "app/cli/optimize_command.h"

#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli/cli_util.h"
#include "app/cli/goal_options.h"
#include "engine/assets.h"
#include "policy/formats/action_file.h"
#include "policy/learning/cycle_optimizer.h"
#include "policy/learning/learning_setup.h"

namespace fg::cli {

namespace {

struct OptimizeOptions {
  std::string task = default_task_name();
  uint64_t seed = 1;
  int threads = 0;
  int generations = 0;
  std::string assets;
  std::string save;
  bool json = false;
  int chain = 1;
  GoalOptions goal;
};

nlohmann::json progress_json(const Task& task, const RolloutResult& r, const Goal& goal) {
  if (task.goal_kind() == GoalKind::kAngle) {
    return {{"radians_toward_goal", r.error_before - r.error_after},
            {"angle_before", r.object_before.angle},
            {"angle_after", r.object_after.angle}};
  }
  return {{"orientation_error_before", task.rotation_error(r.object_before, goal)},
          {"orientation_error_after", task.rotation_error(r.object_after, goal)},
          {"position_error_before", task.position_error(r.object_before, goal)},
          {"position_error_after", task.position_error(r.object_after, goal)},
          {"dropped", r.dropped}};
}

int optimize(const OptimizeOptions& o) {
  const CliAssets loaded = load_cli_assets(o.assets, o.task);
  const Assets& assets = loaded.assets;
  const TaskSections& sections = loaded.sections;
  LearningSetup setup = make_learning_setup(assets, sections);
  if (o.generations > 0) setup.optimizer.max_generations = o.generations;
  const Goal goal = o.goal.resolve(*assets.task);
  const int threads = resolve_threads(o.threads);

  const auto start = std::chrono::steady_clock::now();
  RolloutPool pool(assets, threads);
  SimSnapshot start_state = pool.simulation().initial_snapshot();
  CycleOptimum best = optimize_cycle(pool, setup.basis, assets.hand, start_state, goal,
                                     setup.initial_action, setup.optimizer, setup.rollout, o.seed);
  // --chain: greedy finger gaiting (V = 0), each cycle optimised from where the last ended.
  nlohmann::json chain = nlohmann::json::array();
  for (int c = 1; c < o.chain && !best.rollout.dropped && !best.rollout.holding; ++c) {
    chain.push_back(progress_json(*assets.task, best.rollout, goal));
    Simulation& sim = pool.simulation();
    run_cycle(sim, start_state, goal, decode_action(setup.basis, assets.hand, best.action),
              setup.rollout);
    start_state = sim.save();
    best = optimize_cycle(pool, setup.basis, assets.hand, start_state, goal, best.action,
                          setup.optimizer, setup.rollout, o.seed + c);
  }
  if (o.chain > 1) chain.push_back(progress_json(*assets.task, best.rollout, goal));
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  nlohmann::json terms = nlohmann::json::object();
  for (const auto& [name, value] : best.rollout.terms.named()) terms[name] = value;
  nlohmann::json phases = nlohmann::json::array();
  for (int p = 0; p < 3; ++p) {
    phases.push_back({{"phase", phase_name(static_cast<Phase>(p))},
                      {"seconds", best.rollout.phase_time[p]},
                      {"ended_by", reason_name(best.rollout.phase_end[p])}});
  }
  nlohmann::json out = {
      {"task", assets.task->name()},
      {"goal", assets.task->goal_json(goal)},
      {"objective", best.rollout.objective},
      {"terms", terms},
      {"progress", progress_json(*assets.task, best.rollout, goal)},
      {"error_before", best.rollout.error_before},
      {"error_after_actuation", best.rollout.error_after_actuation},
      {"error_after", best.rollout.error_after},
      {"holding_at_goal", best.rollout.holding},
      {"reached_quality", best.rollout.reached_quality},
      {"phases", phases},
      {"evaluations", best.evaluations},
      {"generations", best.generations},
      {"stop_reason", stop_reason_name(best.stop)},
      {"threads", threads},
      {"seed", o.seed},
      {"wall_seconds", wall},
  };
  if (o.chain > 1) out["chain"] = chain;
  if (!o.save.empty()) {
    ActionFile file;
    file.task = assets.task->name();
    file.coefficients = best.action;
    file.poses = decode_action(setup.basis, assets.hand, best.action);
    file.provenance = {{"goal", assets.task->goal_json(goal)},
                       {"objective", best.rollout.objective},
                       {"seed", o.seed}};
    save_action_file(o.save, file);
  }
  if (o.json) {
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::cout << "optimized one " << assets.task->name() << " cycle: objective "
            << best.rollout.objective << " after " << best.evaluations << " evaluations ("
            << best.generations << " generations, " << stop_reason_name(best.stop) << ") in "
            << wall << " s on " << threads << " threads\n"
            << "task error " << best.rollout.error_before << " -> " << best.rollout.error_after
            << (best.rollout.dropped ? " (DROPPED)" : "") << "\n";
  for (const auto& [name, value] : best.rollout.terms.named())
    std::cout << "  " << name << " " << value << "\n";
  for (const auto& p : phases) {
    std::cout << "  " << p["phase"].get<std::string>() << " " << p["seconds"].get<double>()
              << " s, ended by " << p["ended_by"].get<std::string>() << "\n";
  }
  if (!o.save.empty()) std::cout << "saved " << o.save << "\n";
  return 0;
}

}  // namespace

void add_optimize_command(CLI::App& app, std::function<int()>& action) {
  auto opts = std::make_shared<OptimizeOptions>();
  CLI::App* cmd =
      app.add_subcommand("optimize", "Find one gait cycle with CMA-ES from the task's start state");
  cmd->add_option("--task", opts->task, "Task: " + registered_task_names())->capture_default_str();
  cmd->add_option("--seed", opts->seed, "CMA-ES seed")->capture_default_str();
  add_threads_option(*cmd, opts->threads, "Worker threads (default: all cores)");
  cmd->add_option("--generations", opts->generations,
                  "Most CMA-ES generations (default: the task's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--assets", opts->assets, "Assets folder; default: the shipped one");
  cmd->add_option("--save", opts->save, "Write the best cycle to this action file");
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  cmd->add_option("--chain", opts->chain,
                  "Optimise this many cycles in a row, each from where the last ended (greedy)")
      ->check(CLI::PositiveNumber);
  opts->goal.add_to(*cmd);
  cmd->callback([opts, &action] { action = [opts] { return optimize(*opts); }; });
}

}  // namespace fg::cli
