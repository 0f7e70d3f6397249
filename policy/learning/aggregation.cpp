#include "policy/learning/aggregation.h"

#include <chrono>
#include <cmath>
#include <random>

#include "engine/episode.h"
#include "engine/file_util.h"
#include "engine/json_reader.h"
#include "policy/core/policy_state.h"
#include "policy/learning/value_iteration.h"
#include "policy/task_sections.h"

namespace fg {

namespace {

// A seed from (run seed, round, goal, cycle) alone, so a resumed run repeats every search.
uint64_t mix_seed(uint64_t seed, uint64_t round, uint64_t goal, uint64_t cycle) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (1 + round * 1000003ull + goal * 7919ull + cycle);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

template <class Vec>
std::vector<double> list(const Vec& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

AggregationParams load_aggregation_params(const TaskConfig& task) {
  const JsonReader a = JsonReader(task.document, task.source_file).at("aggregate");
  AggregationParams p;
  p.rounds = static_cast<int>(a.at("rounds").integer_in(1, 1000));
  p.teacher_rounds = static_cast<int>(a.at("teacher_rounds").integer_in(0, 1000));
  p.goals_per_round = static_cast<int>(a.at("goals_per_round").integer_in(1, 100000));
  p.max_cycles = static_cast<int>(a.at("max_cycles").integer_in(1, 1000));
  p.min_goal_rotation = a.at("min_goal_rotation").number_in(0, M_PI);
  if (a.has("k")) p.k = static_cast<int>(a.at("k").integer_in(1, kMaxNeighbours));
  if (a.has("goals_per_episode"))
    p.goals_per_episode = static_cast<int>(a.at("goals_per_episode").integer_in(1, 1000));
  const JsonReader t = a.at("teacher");
  p.teacher.generations = static_cast<int>(t.at("generations").integer_in(0, 10000));
  p.teacher.lambda = static_cast<int>(t.at("lambda").integer_in(4, 10000));
  p.teacher.sigma = t.at("sigma").number_in(1e-6, 10);
  if (t.has("jitter")) p.teacher.jitter = load_start_jitter(t.at("jitter"));
  return p;
}

Aggregator::Aggregator(const Assets& assets, const TaskSections& sections, const PolicyFile& base,
                       const AggregationParams& params, int threads)
    : assets_(assets),
      controller_(sections.controller),
      base_(base),
      params_(params),
      eval_(sections.eval),
      gamma_(sections.learning.gamma),
      refiner_(assets, sections, threads) {}

Aggregator::Aggregator(const Assets& assets, const PolicyFile& base,
                       const AggregationParams& params, int threads)
    : Aggregator(assets, load_task_sections(assets.task->config()), base, params, threads) {}

AggregationRun Aggregator::start(uint64_t seed) const {
  AggregationRun run;
  run.task = assets_.task->name();
  run.seed = seed;
  run.asset_hash = asset_hash(assets_);
  run.rounds = params_.rounds;
  run.teacher_rounds = params_.teacher_rounds;
  run.goals_per_round = params_.goals_per_round;
  run.goals_per_episode = params_.goals_per_episode;
  return run;
}

PolicyFile Aggregator::policy(const AggregationRun& run) const {
  PolicyFile p = base_;
  // A denser S can average more neighbours: k = 16 on 2127 ball states dropped 4 balls in 100
  // stored-action episodes where k = 6 dropped 27.
  if (params_.k > 0 && params_.k != base_.policy.k()) {
    p.policy = KnnPolicy(params_.k);
    for (int i = 0; i < base_.policy.size(); ++i)
      p.policy.add(base_.policy.state(i), base_.policy.stored_value(i),
                   base_.policy.stored_action(i));
  }
  for (const AggregatedState& s : run.states) p.policy.add(s.feature, s.value, s.action);
  return p;
}

void Aggregator::step(AggregationRun& run) {
  if (run.finished()) return;
  const auto t0 = std::chrono::steady_clock::now();
  const Task& task = *assets_.task;
  const LearningSetup& setup = refiner_.setup();
  const ObjectiveParams& w = setup.rollout.objective;

  // A goal is redrawn until it is far enough from where the ball is to need the hand.
  std::mt19937_64 rng(mix_seed(run.seed, run.round, run.next_goal, 999983));
  auto draw_goal = [&](const ObjectState& from) {
    Goal g = task.sample_goal(rng);
    while (task.rotation_error(from, g) < params_.min_goal_rotation) g = task.sample_goal(rng);
    return g;
  };
  const Goal first_goal = draw_goal(ObjectState{});

  // The student is the policy so far; it learns from every label at once.
  PolicyFile student = policy(run);
  const bool teacher_drives = run.round < run.teacher_rounds;
  AggregationRow row;
  row.round = run.round;
  row.goal = run.next_goal;
  row.reached = true;
  int cycle = 0;
  Episode episode(assets_, first_goal, controller_);
  episode.set_action_source([&](const Simulation& sim, const Goal& g) {
    const PolicyState feature = policy_state(sim, g);
    const ActionVector own = student.policy.action(feature);
    const RefinedCycle label =
        refine_cycle(refiner_.pool(), student, setup, assets_.hand, sim.save(), g, params_.teacher,
                     mix_seed(run.seed, run.round, run.next_goal, cycle++));
    AggregatedState s;
    s.feature = feature;
    s.action = label.action;
    s.doomed = label.rollout.dropped;
    if (s.doomed) {
      // The drop penalty in value units: the objective pays `drop` once for a drop and
      // -value * V(s') for the end state, so V = -drop / value ranks a doomed state as a drop.
      s.value = w.value > 0 ? -w.drop / w.value : -w.drop;
    } else {
      // Alg. 1's Bellman target from the teacher's predicted cycle: R + gamma V(s'), with V(s')
      // read back from the objective's value term (LV = -value * V(s')).
      const double next_value = w.value > 0 ? -label.rollout.terms.value / w.value : 0.0;
      s.value = -task.error(label.rollout.object_after, g) + gamma_ * next_value;
    }
    run.states.push_back(s);
    student.policy.add(s.feature, s.value, s.action);
    ++row.labels;
    return teacher_drives ? label.poses : decode_action(student.basis, assets_.hand, own);
  });

  const double dt = episode.sim().dt();
  const int max_steps = static_cast<int>(std::lround(eval_.seconds / dt));
  for (int k = 0; k < params_.goals_per_episode && !episode.stats().dropped; ++k) {
    // Later goals start from wherever the last one left the hand and the ball (the states a
    // user who sets goals one after another puts the policy in).
    const Goal goal = k == 0 ? first_goal : draw_goal(episode.sim().object_state());
    if (k > 0) episode.set_goal(goal);
    const int cycles_before = episode.controller().cycles;
    bool reached = false;
    double inside_since = -1;
    for (int i = 0; i < max_steps; ++i) {
      episode.step();
      if (episode.stats().dropped) break;
      if (within_tolerance(task, eval_, episode.sim().object_state(), goal)) {
        if (inside_since < 0) inside_since = episode.sim().time();
        if (episode.sim().time() - inside_since >= eval_.hold_seconds - 1e-9) {
          reached = true;
          break;
        }
      } else {
        inside_since = -1;
      }
      if (episode.controller().cycles - cycles_before >= params_.max_cycles) break;
    }
    row.reached = row.reached && reached;
  }
  row.dropped = episode.stats().dropped;
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.log.push_back(row);
  if (++run.next_goal >= run.goals_per_round) {
    run.next_goal = 0;
    ++run.round;
  }
}

void save_aggregation_run(const std::string& path, const AggregationRun& run) {
  nlohmann::json states = nlohmann::json::array();
  for (const AggregatedState& s : run.states) {
    nlohmann::json e = policy_state_json(s.feature);
    e["value"] = s.value;
    e["action"] = list(s.action);
    e["doomed"] = s.doomed;
    states.push_back(e);
  }
  nlohmann::json log = nlohmann::json::array();
  for (const AggregationRow& r : run.log) {
    log.push_back({{"round", r.round},
                   {"goal", r.goal},
                   {"labels", r.labels},
                   {"reached", r.reached},
                   {"dropped", r.dropped},
                   {"seconds", r.seconds}});
  }
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(run.asset_hash));
  const nlohmann::json doc = {{"format", "fingergait-aggregation/2"},
                              {"task", run.task},
                              {"seed", run.seed},
                              {"asset_hash", hash},
                              {"rounds", run.rounds},
                              {"teacher_rounds", run.teacher_rounds},
                              {"goals_per_round", run.goals_per_round},
                              {"goals_per_episode", run.goals_per_episode},
                              {"round", run.round},
                              {"next_goal", run.next_goal},
                              {"states", states},
                              {"log", log}};
  write_file_atomically(path, doc.dump() + "\n");
}

AggregationRun load_aggregation_run(const std::string& path) {
  const nlohmann::json doc = JsonReader::parse_file(path);
  const JsonReader root(doc, path);
  if (root.at("format").string() != "fingergait-aggregation/2")
    root.at("format").fail("expected \"fingergait-aggregation/2\"");
  AggregationRun run;
  run.task = root.at("task").string();
  if (!root.at("seed").raw().is_number_unsigned())
    root.at("seed").fail("expected an unsigned integer");
  run.seed = root.at("seed").raw().get<uint64_t>();
  run.asset_hash = root.at("asset_hash").hex64();
  run.rounds = static_cast<int>(root.at("rounds").integer_in(1, 1000));
  run.teacher_rounds = static_cast<int>(root.at("teacher_rounds").integer_in(0, 1000));
  run.goals_per_round = static_cast<int>(root.at("goals_per_round").integer_in(1, 100000));
  run.goals_per_episode = static_cast<int>(root.at("goals_per_episode").integer_in(1, 1000));
  run.round = static_cast<int>(root.at("round").integer_in(0, run.rounds));
  run.next_goal = static_cast<int>(root.at("next_goal").integer_in(0, run.goals_per_round - 1));
  const JsonReader states = root.at("states");
  for (size_t i = 0; i < states.array_size(); ++i) {
    const JsonReader e = states.at(i);
    AggregatedState s;
    s.feature = policy_state_from_json(e);
    s.value = e.at("value").number();
    const auto a = e.at("action").numbers<kActionSize>();
    for (int j = 0; j < kActionSize; ++j) s.action[j] = a[j];
    s.doomed = e.at("doomed").boolean();
    run.states.push_back(s);
  }
  const JsonReader log = root.at("log");
  for (size_t i = 0; i < log.array_size(); ++i) {
    const JsonReader r = log.at(i);
    AggregationRow row;
    row.round = static_cast<int>(r.at("round").integer_in(0, 1000));
    row.goal = static_cast<int>(r.at("goal").integer_in(0, 100000));
    row.labels = static_cast<int>(r.at("labels").integer_in(0, 100000));
    row.reached = r.at("reached").boolean();
    row.dropped = r.at("dropped").boolean();
    row.seconds = r.at("seconds").number();
    run.log.push_back(row);
  }
  return run;
}

std::string aggregation_csv(const AggregationRun& run) {
  std::string out = "round,goal,labels,reached,dropped,seconds\n";
  char buf[128];
  for (const AggregationRow& r : run.log) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,%d,%d,%.3f\n", r.round, r.goal, r.labels,
                  r.reached ? 1 : 0, r.dropped ? 1 : 0, r.seconds);
    out += buf;
  }
  return out;
}

}  // namespace fg
