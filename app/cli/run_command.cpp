#include "app/cli/run_command.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include "app/cli/cli_util.h"
#include "app/cli/goal_options.h"
#include "app/cli/policy_option.h"
#include "engine/assets.h"
#include "engine/episode.h"
#include "engine/file_util.h"
#include "engine/interrupt.h"
#include "engine/snapshot.h"
#include "policy/acting/policy_controller.h"
#include "policy/acting/policy_driver.h"
#include "policy/formats/action_file.h"

namespace fg::cli {

namespace {

struct RunOptions {
  std::string task = default_task_name();
  std::string pose;
  std::string targets;
  double seconds = 10.0;
  std::string assets;
  bool json = false;
  std::optional<uint64_t> seed;
  std::string action;
  std::string policy;
  bool use_policy = false;
  int cycles = 0;
  RefineOptions refine;
  std::string trace;
  GoalOptions goal;
};

// One CSV row per step: time, phase, q1..q20, object pose, task error, quality, finger forces.
std::string trace_header() {
  std::string h = "time,phase";
  for (int j = 0; j < kNumJoints; ++j) h += "," + joint_name(j);
  h += ",obj_x,obj_y,obj_z,obj_qw,obj_qx,obj_qy,obj_qz,obj_angle,task_error,grasp_quality";
  for (int f = 0; f < kNumFingers; ++f) h += std::string(",force_") + kFingerNames[f];
  return h + "\n";
}

void append_trace_row(std::string& out, const Episode& e) {
  const Simulation& sim = e.sim();
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    out += buf;
  };
  std::snprintf(buf, sizeof buf, "%.6f", sim.time());
  out += buf;
  out += ",";
  out += e.controller_active() ? phase_name(e.controller().phase) : "fixed";
  const JointVector q = sim.joint_angles();
  for (int j = 0; j < kNumJoints; ++j) num(q[j]);
  const ObjectState o = sim.object_state();
  for (int k = 0; k < 3; ++k) num(o.position[k]);
  num(o.orientation.w());
  num(o.orientation.x());
  num(o.orientation.y());
  num(o.orientation.z());
  num(o.angle);
  num(e.task_error());
  num(sim.grasp_quality());
  for (double f : sim.finger_forces()) num(f);
  out += "\n";
}

int run(const RunOptions& o) {
  const CliAssets loaded = load_cli_assets(o.assets, o.task);
  const Assets& assets = loaded.assets;
  const TaskSections& sections = loaded.sections;
  JointVector targets = assets.start_pose();
  if (!o.pose.empty()) targets = assets.poses.get(o.pose);
  if (!o.targets.empty()) {
    const auto v = parse_number_list(o.targets, kNumJoints, "--targets");
    for (int i = 0; i < kNumJoints; ++i) targets[i] = v[i];
  }
  Episode episode(assets, o.goal.resolve(*assets.task, o.seed), sections.controller);
  std::optional<PolicyFile> policy;
  std::unique_ptr<PolicyDriver> driver;
  RefineParams refine;
  if (o.use_policy) {
    policy = load_policy_or_shipped(o.policy, assets, sections);
    refine = resolve_refine(o.refine, sections.refine);
    driver = std::make_unique<PolicyDriver>(assets, sections, *policy, refine,
                                            PlannerClock::kBudgeted, resolve_threads(0));
    episode.set_action_source(driver->source());
  } else if (!o.action.empty()) {
    const ActionFile file = load_action_file(o.action, assets.hand, assets.task->name());
    episode.set_action_source(
        [poses = file.poses](const Simulation&, const Goal&) { return poses; });
  } else {
    episode.set_targets(targets);
  }

  // The trace streams to disk in chunks, so memory stays flat however long the run; the file
  // appears only when the run completes.
  std::optional<AtomicFileWriter> trace_file;
  std::string trace;
  int64_t trace_rows = 0;
  if (!o.trace.empty()) {
    trace_file.emplace(o.trace);
    trace = trace_header();
  }
  // Whoever stops a long traced run (Ctrl+C, SIGTERM) usually wants what it recorded: the run
  // ends after the current step and the rows so far become the trace, a complete CSV file. A
  // second signal ends it at once, leaving nothing. Without a trace there is nothing to keep.
  std::optional<StopRequest> stop;
  if (trace_file) stop.emplace();
  constexpr size_t kTraceChunk = 1 << 20;
  const auto start = std::chrono::steady_clock::now();
  const int64_t steps = static_cast<int64_t>(std::llround(o.seconds / assets.world.dt));
  // On a terminal a long run says how far it is every few seconds, as train does.
  const bool show_progress = ::isatty(STDERR_FILENO) == 1;
  auto next_progress = start + std::chrono::seconds(5);
  for (int64_t i = 0; i < steps; ++i) {
    if (stop && stop->requested()) break;
    episode.step();
    if (show_progress && (i & 255) == 0 && std::chrono::steady_clock::now() >= next_progress) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double done = static_cast<double>(i + 1) / static_cast<double>(steps);
      std::fprintf(stderr, "run: %.1f of %.1f simulated s (%.1f %%), %.1fx real time, ETA %s\n",
                   episode.sim().time(), o.seconds, 100 * done, episode.sim().time() / elapsed,
                   format_duration(elapsed * (1 - done) / done).c_str());
      next_progress += std::chrono::seconds(5);
    }
    if (trace_file) {
      append_trace_row(trace, episode);
      ++trace_rows;
      if (trace.size() >= kTraceChunk) {
        trace_file->append(trace);
        trace.clear();
      }
    }
    if (o.cycles > 0 && episode.controller().cycles >= o.cycles) break;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (trace_file) {
    trace_file->append(trace);
    trace_file->commit();
  }
  // Stopped: no report on stdout (it would read as a finished run), and the process ends by the
  // signal so that a shell loop of runs stops too.
  if (stop && stop->requested()) {
    const double t = episode.sim().time();
    std::fprintf(stderr,
                 "run: interrupted by %s after %.3f of %g simulated s; the trace of those %.3f s "
                 "(%lld rows) is in %s\n",
                 signal_name(stop->requested()), t, o.seconds, t,
                 static_cast<long long>(trace_rows), o.trace.c_str());
    die_by_signal(stop->requested());
  }

  const Simulation& sim = episode.sim();
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact& c : sim.contacts()) contacts.push_back(to_json(c));
  nlohmann::json forces = nlohmann::json::object();
  const auto per_finger = sim.finger_forces();
  for (int f = 0; f < kNumFingers; ++f) forces[kFingerNames[f]] = per_finger[f];
  nlohmann::json out = {
      {"task", assets.task->name()},
      {"sim_seconds", sim.time()},
      {"steps", sim.steps()},
      {"wall_seconds", wall},
      {"goal", assets.task->goal_json(episode.goal())},
      {"object", to_json(sim.object_state())},
      {"task_error", episode.task_error()},
      {"grasp_quality", sim.grasp_quality()},
      {"max_grasp_quality", episode.stats().max_grasp_quality},
      {"contacts", contacts},
      {"finger_forces", forces},
      {"dropped", episode.stats().dropped},
      {"cycles", episode.controller().cycles},
      {"state_hash", hash_hex(snapshot_hash(sim.save()))},
      {"warnings",
       {{"nan_resets", sim.warnings().nan_resets},
        {"solver_messages", sim.warnings().solver_messages}}},
  };
  if (refining(refine)) {
    out["refine"] = refine_json(refine);
    out["planner"] = planner_json(driver->planner()->stats());
  }
  if (o.json) {
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::cout << "task " << out["task"].get<std::string>() << ": " << sim.steps() << " steps, "
            << sim.time() << " s simulated in " << wall << " s ("
            << sim.time() / std::max(wall, 1e-9) << "x real time)\n"
            << "task error " << episode.task_error() << ", grasp quality " << sim.grasp_quality()
            << " (max " << episode.stats().max_grasp_quality << "), " << sim.contacts().size()
            << " contacts, " << (episode.stats().dropped ? "DROPPED" : "in hand") << "\n";
  if (assets.task->goal_kind() == GoalKind::kAngle)
    std::cout << assets.task->name() << " angle " << sim.object_state().angle << " rad (goal "
              << episode.goal().angle << ")\n";
  for (int f = 0; f < kNumFingers; ++f)
    std::cout << "  " << kFingerNames[f] << " force " << per_finger[f] << " N\n";
  if (sim.warnings().nan_resets > 0)
    std::cout << "warning: " << sim.warnings().nan_resets << " NaN resets\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, std::function<int()>& action) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd =
      app.add_subcommand("run", "Simulate headless with fixed PD targets and report the outcome");
  cmd->add_option("--task", opts->task, "Task: " + registered_task_names())->capture_default_str();
  auto* pose = cmd->add_option("--pose", opts->pose, "Hold this named pose from poses.json");
  auto* targets =
      cmd->add_option("--targets", opts->targets, "Hold these 20 joint angles q1,...,q20 (rad)")
          ->excludes(pose);
  cmd->add_option("--seconds", opts->seconds, "Simulated seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--assets", opts->assets,
                  "Assets folder (hand, poses, tasks); default: the shipped one");
  cmd->add_flag("--json", opts->json, "Print one JSON object");
  auto* action_opt = cmd->add_option("--action", opts->action,
                                     "Replay this saved cycle (from optimize --save) every cycle");
  action_opt->excludes(pose)->excludes(targets);
  auto* policy_opt =
      cmd->add_option(
             "--policy", opts->policy,
             "Drive the hand with this policy file (\"\" or omitted value: the shipped one)")
          ->expected(0, 1)
          ->excludes(action_opt)
          ->excludes(pose)
          ->excludes(targets);
  cmd->add_option("--cycles", opts->cycles,
                  "With --action or --policy: stop after this many completed cycles")
      ->check(CLI::PositiveNumber);
  add_refine_options(*cmd, opts->refine);
  cmd->add_option("--trace", opts->trace, "Write one CSV row per step to this file");
  opts->goal.add_to(*cmd);
  cmd->add_option("--seed", opts->seed,
                  "With no explicit goal, draw one uniformly from the task's goal range");
  cmd->callback([opts, &action, policy_opt] {
    opts->use_policy = policy_opt->count() > 0;
    if (opts->refine.generations && !opts->use_policy)
      throw CLI::ValidationError("run", "--refine refines a policy: give --policy");
    action = [opts] { return run(*opts); };
  });
}

}  // namespace fg::cli
