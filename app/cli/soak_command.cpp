#include "app/cli/soak_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/cli/cli_util.h"
#include "app/cli/policy_option.h"
#include "engine/assets.h"
#include "policy/measuring/soak.h"

namespace fg::cli {

namespace {

// A bound on what a mistyped --seconds can ask for: about 12 days of simulated time.
constexpr double kMaxSoakSeconds = 1e6;
// A bound on the samples kept (the report is held in memory until the end).
constexpr double kMaxSamples = 1e5;

struct SoakOptions {
  std::string task = default_task_name();
  std::string policy;
  double seconds = 3600;
  double sample_every = 60;
  uint64_t seed = 1;
  std::optional<double> perturb_rate;
  std::optional<double> perturb_impulse;
  int threads = 1;
  RefineOptions refine;
  std::string assets;
  bool json = false;
};

nlohmann::json sample_json(const SoakSample& s) {
  return {{"simulated_seconds", s.simulated_seconds},
          {"goals", s.goals},
          {"successes", s.successes},
          {"already_met", s.already_met},
          {"drops", s.drops},
          {"nan_resets", s.nan_resets},
          {"pushes", s.pushes},
          {"rss_kib", s.measured}};
}

int run_soak(const SoakOptions& o) {
  const CliAssets loaded = load_cli_assets(o.assets, o.task);
  const Assets& assets = loaded.assets;
  const TaskSections& sections = loaded.sections;
  const PolicyFile policy = load_policy_or_shipped(o.policy, assets, sections);
  if (o.seconds / o.sample_every > kMaxSamples)
    throw std::invalid_argument("--sample-every: expected at most 100000 samples over --seconds");
  SoakParams params;
  params.seconds = o.seconds;
  params.sample_every = o.sample_every;
  params.seed = o.seed;
  params.eval = sections.eval;
  params.eval.perturb = sections.perturb;
  if (o.perturb_rate) params.eval.perturb.rate = *o.perturb_rate;
  if (o.perturb_impulse) params.eval.perturb.impulse = *o.perturb_impulse;
  params.eval.perturb_seed = o.seed;
  params.refine = resolve_refine(o.refine, sections.refine);
  params.threads = resolve_threads(o.threads);

  // On a terminal each sample is a progress line, as train and run give.
  const bool show_progress = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  int samples = 0;
  const SoakReport report = soak(assets, sections, policy, params, [&](const SoakSample& totals) {
    const long rss = resident_kib();
    if (show_progress && samples++ > 0) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double done = std::min(1.0, totals.simulated_seconds / params.seconds);
      std::fprintf(stderr,
                   "soak: %.0f of %.0f simulated s, %d goals (%d reached, %d drops), %ld KiB "
                   "resident, ETA %s\n",
                   totals.simulated_seconds, params.seconds, totals.goals, totals.successes,
                   totals.drops, rss, format_duration(elapsed * (1 - done) / done).c_str());
    }
    return rss;
  });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Growth is measured from the first sample after the start, once the first goals have
  // allocated what a run keeps (caches, the planner's simulations).
  const long warm = report.samples.size() > 2 ? report.samples[1].measured : -1;
  const long last = report.final.measured;
  const double growth = warm > 0 && last > 0 ? static_cast<double>(last - warm) / warm : -1;
  nlohmann::json samples_json = nlohmann::json::array();
  for (const SoakSample& s : report.samples) samples_json.push_back(sample_json(s));
  nlohmann::json summary = sample_json(report.final);
  summary["seed"] = o.seed;
  summary["perturb"] = {{"rate", params.eval.perturb.rate},
                        {"impulse", params.eval.perturb.impulse}};
  summary["refine"] = refining(params.refine) ? refine_json(params.refine) : nlohmann::json();
  summary["rss_growth"] = growth;
  summary["state_hash"] = hash_hex(report.state_hash);
  summary["wall_seconds"] = wall;
  if (o.json) {
    std::cout << nlohmann::json{{"task", assets.task->name()},
                                {"summary", summary},
                                {"samples", samples_json}}
                     .dump()
              << "\n";
    return 0;
  }
  const SoakSample& f = report.final;
  std::cout << assets.task->name() << " soak: " << f.simulated_seconds << " simulated s, "
            << f.goals << " goals (" << f.successes << " reached, " << f.already_met
            << " met at the start), " << f.drops << " drops, " << f.nan_resets << " NaN resets, "
            << f.pushes << " pushes; resident " << warm << " -> " << last << " KiB ("
            << growth * 100 << " %); " << wall << " s wall\n";
  return 0;
}

}  // namespace

long resident_kib() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  if (!(statm >> size >> resident)) return -1;
  return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

void add_soak_command(CLI::App& app, std::function<int()>& action) {
  auto o = std::make_shared<SoakOptions>();
  CLI::App* cmd = app.add_subcommand(
      "soak",
      "Random goals one after another with pushes for a long simulated time, sampling memory");
  cmd->add_option("--task", o->task, "Task")->capture_default_str();
  cmd->add_option("--policy", o->policy, "Policy file (default: the task's shipped policy)");
  cmd->add_option("--seconds", o->seconds, "Simulated seconds in all")
      ->check(CLI::Range(0.017, kMaxSoakSeconds))
      ->capture_default_str();
  cmd->add_option("--sample-every", o->sample_every, "Simulated seconds between memory samples")
      ->check(CLI::Range(0.017, kMaxSoakSeconds))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the goals and the pushes")->capture_default_str();
  cmd->add_option("--perturb-rate", o->perturb_rate,
                  "Mean pushes per simulated second (default: the task's \"perturb\" section)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--perturb-impulse", o->perturb_impulse,
                  "Size of each push in N*s (default: the task's)")
      ->check(CLI::Range(0.0, 1.0));
  add_threads_option(*cmd, o->threads, "Planner threads when refining (default: 1)");
  add_refine_options(*cmd, o->refine);
  cmd->add_option("--assets", o->assets, "Assets folder; default: the shipped one");
  cmd->add_flag("--json", o->json, "Print one JSON object with every sample");
  cmd->callback([o, &action] { action = [o] { return run_soak(*o); }; });
}

}  // namespace fg::cli
