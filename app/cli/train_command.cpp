#include "app/cli/train_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/cli/cli_util.h"
#include "engine/asset_error.h"
#include "engine/assets.h"
#include "engine/file_util.h"
#include "policy/cluster/cluster.h"
#include "policy/formats/policy_file.h"
#include "policy/learning/aggregation.h"
#include "policy/learning/library_training.h"
#include "policy/learning/value_iteration.h"

namespace fg::cli {

namespace {

struct TrainOptions {
  std::string task = default_task_name();
  std::string out;
  int states = 0;
  int sweeps = 0;
  int threads = 0;
  int generations = 0;
  uint64_t seed = 1;
  bool resume = false;
  bool quiet = false;
  std::string assets;
  /// Dataset aggregation on top of this trained policy instead of value iteration.
  std::string aggregate;
  int rounds = 0;
  int teacher_rounds = -1;
  int goals = 0;
  int goals_per_episode = 0;
  /// Grow a cycle library on top of this trained policy instead of value iteration.
  std::string library;
};

// Removes temporary files (OUT...tmp.<pid>) that a run killed while writing left behind.
void clear_stale_temp_files(const std::string& out) {
  const std::filesystem::path out_path(out);
  const std::filesystem::path out_dir = out_path.has_parent_path() ? out_path.parent_path() : ".";
  if (!std::filesystem::is_directory(out_dir)) return;
  for (const auto& f : std::filesystem::directory_iterator(out_dir)) {
    const std::string name = f.path().filename().string();
    if (name.rfind(out_path.filename().string() + ".", 0) == 0 &&
        name.find(".tmp.") != std::string::npos) {
      std::filesystem::remove(f.path());
    }
  }
}

// `train --aggregate BASE`: DAgger rounds on top of a trained policy
// (policy/learning/aggregation.h).
int aggregate(const TrainOptions& o) {
  if (cluster_size() > 1)
    throw std::invalid_argument("train --aggregate: runs in one process; start it without mpirun");
  const CliAssets loaded = load_cli_assets(o.assets, o.task);
  const Assets& assets = loaded.assets;
  const TaskSections& sections = loaded.sections;
  const PolicyFile base = load_policy_file(o.aggregate, assets, sections);
  // The error reading a missing "aggregate" section gives (policy/learning/aggregation.cpp); the
  // typed sections hold it only when the task file has it.
  if (!sections.aggregation)
    throw AssetError(assets.task->config().source_file, "aggregate", "missing required field");
  AggregationParams params = *sections.aggregation;
  if (o.rounds > 0) params.rounds = o.rounds;
  if (o.teacher_rounds >= 0) params.teacher_rounds = o.teacher_rounds;
  if (o.goals > 0) params.goals_per_round = o.goals;
  if (o.goals_per_episode > 0) params.goals_per_episode = o.goals_per_episode;
  const int threads = resolve_threads(o.threads);
  const std::string checkpoint = o.out + ".checkpoint.json";
  const std::string log = o.out + ".aggregation.csv";
  clear_stale_temp_files(o.out);

  Aggregator aggregator(assets, sections, base, params, threads);
  AggregationRun run;
  if (o.resume && std::filesystem::exists(checkpoint)) {
    run = load_aggregation_run(checkpoint);
    if (run.task != assets.task->name() || run.seed != o.seed ||
        run.asset_hash != asset_hash(assets) || run.rounds != params.rounds ||
        run.teacher_rounds != params.teacher_rounds ||
        run.goals_per_round != params.goals_per_round ||
        run.goals_per_episode != params.goals_per_episode) {
      throw std::invalid_argument(checkpoint +
                                  ": was started with another task, seed, assets or aggregate "
                                  "section; remove it or drop --resume");
    }
    std::cerr << "resuming " << checkpoint << " at round " << run.round + 1 << ", goal "
              << run.next_goal + 1 << "\n";
  } else {
    run = aggregator.start(o.seed);
    save_aggregation_run(checkpoint, run);
  }
  const auto start = std::chrono::steady_clock::now();
  int done_here = 0;
  while (!run.finished()) {
    const int round = run.round, goal = run.next_goal;
    aggregator.step(run);
    ++done_here;
    save_aggregation_run(checkpoint, run);
    write_file_atomically(log, aggregation_csv(run));
    // The policy so far, after every round, so a long run can be measured while it goes on.
    if (run.next_goal == 0) save_policy_file(o.out, aggregator.policy(run));
    if (!o.quiet) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double per_goal = elapsed / done_here;
      const int left =
          run.finished() ? 0 : (run.rounds - run.round) * run.goals_per_round - run.next_goal;
      const AggregationRow& last = run.log.back();
      std::cerr << "round " << round + 1 << "/" << run.rounds << ", goal " << goal + 1 << " of "
                << run.goals_per_round << ": " << last.labels << " labels, "
                << (last.dropped   ? "dropped"
                    : last.reached ? "reached"
                                   : "not reached")
                << "; " << run.states.size() << " labelled states, " << per_goal << " s/goal, ETA "
                << format_duration(per_goal * left) << "\n";
    }
  }
  PolicyFile file = aggregator.policy(run);
  double total_seconds = 0;
  int labels = 0;
  for (const AggregationRow& r : run.log) total_seconds += r.seconds, labels += r.labels;
  // Each aggregation on top of the base is appended, so the file tells its whole recipe.
  if (!file.training.contains("aggregations"))
    file.training["aggregations"] = nlohmann::json::array();
  file.training["aggregations"].push_back({{"base", o.aggregate},
                                           {"seed", o.seed},
                                           {"rounds", run.rounds},
                                           {"teacher_rounds", run.teacher_rounds},
                                           {"goals_per_round", run.goals_per_round},
                                           {"goals_per_episode", run.goals_per_episode},
                                           {"labels", labels},
                                           {"threads", threads},
                                           {"seconds", total_seconds}});
  save_policy_file(o.out, file);
  std::cout << "wrote " << o.out << ": " << file.policy.size() << " states (" << labels
            << " labelled in " << run.rounds << " rounds), " << total_seconds
            << " s of aggregation; log in " << log << "\n";
  std::filesystem::remove(checkpoint);
  return 0;
}

// What a library run's result depends on besides the assets (checked by the policy's hash): the
// base policy, the seed, the training and scoring numbers, the planner stage's search. A resume
// must find them unchanged.
nlohmann::json library_run_settings(const TrainOptions& o, const PolicyFile& base,
                                    const LibraryTrainingParams& p, const CycleLibraryParams& c,
                                    const RefineParams& r) {
  return {
      {"base", o.library},
      {"base_states", base.policy.size()},
      {"base_value_sum",
       [&] {
         double sum = 0;
         for (int i = 0; i < base.policy.size(); ++i) sum += base.policy.stored_value(i);
         return sum;
       }()},
      {"seed", o.seed},
      {"base_goals", p.base_goals},
      {"planner_goals", p.planner_goals},
      {"rounds", p.rounds},
      {"goals_per_round", p.goals_per_round},
      {"sequential_rounds", p.sequential_rounds},
      {"goals_per_sequence", p.goals_per_sequence},
      {"tight_rounds", p.tight_rounds},
      {"tight_hold", p.tight_hold},
      {"pushed_rounds", p.pushed_rounds},
      {"push_rate", p.push_rate},
      {"push_impulse", p.push_impulse},
      {"training_fallback_margin", p.fallback_margin},
      {"training_max_distance", p.max_distance},
      {"scoring",
       {c.k, c.position_weight, c.distance_cost, c.drop_cost, c.position_slack, c.position_cost,
        c.depth, c.beam}},
      {"planner", {r.generations, r.lambda, r.sigma, r.seed, r.rollouts_per_second, r.neighbours}}};
}

nlohmann::json stage_json(const LibraryStage& s) {
  return {{"stage", s.name},
          {"goals", s.goals},
          {"success_rate_nontrivial", s.success_rate_nontrivial},
          {"drops", s.drops},
          {"records", s.records},
          {"seconds", s.seconds}};
}

// `train --library BASE`: grows a cycle library on top of a trained policy
// (policy/learning/library_training.h). The checkpoint is the policy so far with the stages done,
// saved after every stage.
int grow_library(const TrainOptions& o) {
  if (cluster_size() > 1)
    throw std::invalid_argument("train --library: runs in one process; start it without mpirun");
  const CliAssets loaded = load_cli_assets(o.assets, o.task);
  const Assets& assets = loaded.assets;
  const TaskSections& sections = loaded.sections;
  // The library grows on the base's k-NN; cycles the base may have recorded are not kept.
  PolicyFile base = load_policy_file(o.library, assets, sections);
  base.library = CycleLibrary();
  if (!sections.library)
    throw AssetError(assets.task->config().source_file, "library",
                     "missing: train --library needs this section");
  const LibraryTrainingParams params = *sections.library_training;
  const int threads = resolve_threads(o.threads);
  const std::string checkpoint = o.out + ".checkpoint.json";
  const std::string log = o.out + ".library.csv";
  clear_stale_temp_files(o.out);

  const RefineParams refine = sections.refine;
  const CycleLibraryParams scoring = *sections.library;
  const LibraryTrainer trainer(assets, sections, base, params, refine, threads, o.seed);
  const nlohmann::json settings = library_run_settings(o, base, params, scoring, refine);
  PolicyFile policy = trainer.start(scoring);
  std::vector<LibraryStage> stages;
  if (o.resume && std::filesystem::exists(checkpoint)) {
    policy = load_policy_file(checkpoint, assets, sections);
    if (!policy.training.contains("library_run"))
      throw std::invalid_argument(checkpoint +
                                  ": is not the checkpoint of a `train --library` run; remove it "
                                  "or drop --resume");
    const nlohmann::json& run = policy.training.at("library_run");
    if (run.at("settings") != settings)
      throw std::invalid_argument(checkpoint +
                                  ": was started with another base, seed, library or refine "
                                  "section; remove it or drop --resume");
    for (const nlohmann::json& s : run.at("stages"))
      stages.push_back({s.at("stage"), s.at("goals"), s.at("success_rate_nontrivial"),
                        s.at("drops"), s.at("records"), s.at("seconds")});
    std::cerr << "resuming " << checkpoint << " after " << stages.size() << " of "
              << trainer.stages() << " stages\n";
  }
  while (static_cast<int>(stages.size()) < trainer.stages()) {
    const int stage = static_cast<int>(stages.size());
    stages.push_back(trainer.run_stage(stage, policy));
    nlohmann::json done = nlohmann::json::array();
    for (const LibraryStage& s : stages) done.push_back(stage_json(s));
    policy.training["library_run"] = {{"settings", settings}, {"stages", done}};
    save_policy_file(checkpoint, policy);
    write_file_atomically(log, library_stages_csv(stages));
    if (!o.quiet) {
      const LibraryStage& s = stages.back();
      std::cerr << "stage " << stage + 1 << "/" << trainer.stages() << " (" << s.name
                << "): " << s.goals << " goals, " << s.success_rate_nontrivial * 100
                << " % of the non-trivial ones, " << s.drops << " drops; " << s.records
                << " records (" << policy.library.size() << " in all), " << s.seconds << " s\n";
    }
  }
  double seconds = 0;
  for (const LibraryStage& s : stages) seconds += s.seconds;
  nlohmann::json library = policy.training["library_run"];
  policy.training.erase("library_run");
  library["records"] = policy.library.size();
  library["threads"] = threads;
  library["seconds"] = seconds;
  policy.training["library"] = library;
  save_policy_file(o.out, policy);
  std::cout << "wrote " << o.out << ": " << policy.library.size() << " recorded cycles in "
            << stages.size() << " stages, " << seconds << " s; log in " << log << "\n";
  remove_policy_file(checkpoint);
  return 0;
}

int train(const TrainOptions& o) {
  if (!o.aggregate.empty() && !o.library.empty())
    throw std::invalid_argument("train: give --aggregate or --library, not both");
  if (o.aggregate.empty() &&
      (o.rounds > 0 || o.teacher_rounds >= 0 || o.goals > 0 || o.goals_per_episode > 0))
    throw std::invalid_argument(
        "train: --rounds, --teacher-rounds, --goals and --goals-per-episode apply to "
        "--aggregate (a --library run takes its rounds from the task's \"library\" section)");
  if (!o.aggregate.empty()) return aggregate(o);
  if (!o.library.empty()) return grow_library(o);
  const CliAssets loaded = load_cli_assets(o.assets, o.task);
  const Assets& assets = loaded.assets;
  const TaskSections& sections = loaded.sections;
  const LearningSetup setup = make_learning_setup(assets, sections);
  LearningParams params = sections.learning;
  if (o.generations > 0) params.generations = o.generations;
  const int threads = resolve_threads(o.threads);
  const int bootstrap = o.states > 0 ? o.states : params.bootstrap_states;
  const int sweeps = o.sweeps > 0 ? o.sweeps : params.sweeps;
  const std::string checkpoint = o.out + ".checkpoint.json";
  const std::string curve = o.out + ".curve.csv";

  // In an MPI job every rank runs this same loop (in step: each generation's candidates are
  // split over the ranks and their results exchanged); rank 0 alone writes and prints.
  const bool leader = cluster_leader();
  if (leader) clear_stale_temp_files(o.out);

  ValueIteration vi(assets, setup, params, threads);
  vi.distribute_over_ranks();
  TrainingRun run;
  if (o.resume && std::filesystem::exists(checkpoint)) {
    run = load_training_run(checkpoint);
    if (run.task != assets.task->name() || run.seed != o.seed ||
        run.asset_hash != asset_hash(assets)) {
      throw std::invalid_argument(
          checkpoint +
          ": was started with another task, seed or assets; remove it or drop --resume");
    }
    if (leader)
      std::cerr << "resuming " << checkpoint << " at sweep " << run.sweep + 1 << ", state "
                << run.next + 1 << "\n";
  } else {
    run = vi.start(o.seed, bootstrap, sweeps);
    if (leader) save_training_run(checkpoint, run);
  }

  const auto start = std::chrono::steady_clock::now();
  int done_here = 0;
  while (!run.finished()) {
    const int sweep = run.sweep, index = run.next, of = run.sweep_size;
    vi.step(run);
    ++done_here;
    if (!leader) continue;
    save_training_run(checkpoint, run);
    write_file_atomically(curve, curve_csv(run));
    if (!o.quiet && !run.curve.empty()) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double per_state = elapsed / done_here;
      const int left = run.finished() ? 0
                                      : (run.sweep_size - run.next) +
                                            (run.sweeps - run.sweep - 1) * run.sweep_size;
      const CurveRow& last = run.curve.back();
      std::cerr << "sweep " << sweep + 1 << "/" << run.sweeps << ", state " << index + 1 << " of "
                << of << " (" << run.entries.size() << " in S), mean value " << last.mean_value
                << ", last error " << last.error_before << " -> " << last.error_after << ", "
                << per_state << " s/state, ETA " << format_duration(per_state * left) << "\n";
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!leader) return 0;

  PolicyFile file;
  file.task = assets.task->name();
  file.asset_hash = asset_hash(assets);
  file.basis = setup.basis;
  file.policy = vi.policy(run);
  double total_seconds = 0;
  for (const CurveRow& r : run.curve) total_seconds += r.seconds;
  file.training = {{"seed", o.seed},
                   {"bootstrap_states", bootstrap},
                   {"sweeps", run.sweeps},
                   {"threads", threads},
                   {"ranks", cluster_size()},
                   {"optimised_states", run.curve.size()},
                   {"training_seconds", total_seconds}};
  if (cluster_size() > 1) {
    const ExchangeStats x = cluster_exchange_stats();
    file.training["exchanges"] = x.exchanges;
    file.training["exchange_seconds"] = x.seconds;
  }
  save_policy_file(o.out, file);
  std::cout << "wrote " << o.out << ": " << file.policy.size() << " states after " << run.sweeps
            << " sweeps, " << run.curve.size() << " optimisations, " << total_seconds
            << " s of training (" << wall << " s in this run); learning curve in " << curve << "\n";
  std::filesystem::remove(checkpoint);
  return 0;
}

}  // namespace

void add_train_command(CLI::App& app, std::function<int()>& action) {
  auto opts = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "train", "Learn a policy by value iteration (checkpoints after every state)");
  cmd->add_option("--task", opts->task, "Task")->capture_default_str();
  cmd->add_option("--out", opts->out, "Policy file to write (checkpoint: OUT.checkpoint.json)")
      ->required();
  cmd->add_option("--states", opts->states, "Bootstrap states (default: the task's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--sweeps", opts->sweeps, "Value-iteration sweeps (default: the task's)")
      ->check(CLI::PositiveNumber);
  add_threads_option(*cmd, opts->threads, "Worker threads (default: all cores)");
  cmd->add_option("--generations", opts->generations,
                  "CMA-ES generations per state (default: the task's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opts->seed, "Seed")->capture_default_str();
  cmd->add_flag("--resume", opts->resume, "Continue from OUT.checkpoint.json when it exists");
  cmd->add_flag("--quiet", opts->quiet, "No progress lines");
  cmd->add_option("--assets", opts->assets, "Assets folder; default: the shipped one");
  cmd->add_option("--aggregate", opts->aggregate,
                  "Instead of value iteration: dataset aggregation (the task's \"aggregate\" "
                  "section) on top of this trained policy; writes OUT after every round");
  cmd->add_option("--library", opts->library,
                  "Instead of value iteration: grow a library of recorded cycles (the task's "
                  "\"library\" section) on top of this trained policy");
  cmd->add_option("--rounds", opts->rounds, "With --aggregate: rounds (default: the task's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--teacher-rounds", opts->teacher_rounds,
                  "With --aggregate: rounds the teacher drives (default: the task's)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--goals", opts->goals, "With --aggregate: goals per round (default: the task's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--goals-per-episode", opts->goals_per_episode,
                  "With --aggregate: goals an episode runs in a row, each from where the last "
                  "ended (default: the task's, else 1)")
      ->check(CLI::Range(1, 1000));
  cmd->callback([opts, &action] { action = [opts] { return train(*opts); }; });
}

}  // namespace fg::cli
