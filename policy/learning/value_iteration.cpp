#include "policy/learning/value_iteration.h"

#include <chrono>
#include <random>

#include "engine/file_util.h"
#include "engine/json_reader.h"
#include "policy/acting/policy_controller.h"
#include "policy/formats/policy_file.h"
#include "policy/learning/cycle_optimizer.h"

namespace fg {

namespace {

// Seed of one state's search from (run seed, sweep, index) alone.
uint64_t state_seed(uint64_t seed, int sweep, int index) {
  uint64_t z =
      seed + 0x9E3779B97F4A7C15ull * (1 + static_cast<uint64_t>(sweep) * 1000003ull + index);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

const std::vector<int>& release_coordinates() {
  static const std::vector<int> coords = [] {
    std::vector<int> c;
    for (int i = 2 * kPoseComponents; i < kActionSize; ++i) c.push_back(i);
    return c;
  }();
  return coords;
}

}  // namespace

double bellman_update(double old_value, bool visited, double reward, double next_value,
                      double gamma, double alpha) {
  const double target = reward + gamma * next_value;
  return visited ? alpha * target + (1 - alpha) * old_value : target;
}

LearningParams load_learning_params(const TaskConfig& task) {
  const JsonReader root(task.document, task.source_file);
  const JsonReader l = root.at("learning");
  LearningParams p;
  p.gamma = l.at("gamma").number_in(0, 1);
  p.alpha = l.at("alpha").number_in(0, 1);
  p.novelty_threshold = l.at("novelty_threshold").number_in(1e-6, 100);
  p.max_states = static_cast<int>(l.at("max_states").integer_in(1, 100000));
  p.bootstrap_states = static_cast<int>(l.at("bootstrap_states").integer_in(1, 100000));
  p.sweeps = static_cast<int>(l.at("sweeps").integer_in(1, 1000));
  p.generations = static_cast<int>(l.at("generations").integer_in(1, 100000));
  p.pose_blend = l.at("pose_blend").number_in(0, 1);
  p.settle_seconds = l.at("settle_seconds").number_in(0, 10);
  return p;
}

ValueIteration::ValueIteration(const Assets& assets, const LearningSetup& setup,
                               const LearningParams& params, int threads)
    : assets_(assets), setup_(setup), params_(params), pool_(assets, threads) {}

TrainingRun ValueIteration::start(uint64_t seed, int bootstrap, int sweeps) {
  TrainingRun run;
  run.task = assets_.task->name();
  run.seed = seed;
  run.sweeps = sweeps;
  run.asset_hash = asset_hash(assets_);
  std::mt19937_64 rng(seed);
  Simulation& sim = pool_.simulation();
  const JointVector start_pose = assets_.start_pose();
  const int settle_steps = static_cast<int>(std::lround(params_.settle_seconds / sim.dt()));
  // Bootstrap (Alg. 1): random goals, and the hand moved part way toward a random natural pose
  // and settled there, so every state is one the physics can be in.
  while (static_cast<int>(run.entries.size()) < bootstrap) {
    TrainingEntry e;
    e.goal = assets_.task->sample_goal(rng);
    const auto& other = assets_.poses.poses[rng() % assets_.poses.poses.size()].second;
    const double u = params_.pose_blend * uniform01(rng);
    sim.restore(sim.initial_snapshot());
    sim.set_targets(start_pose + u * (other - start_pose));
    for (int i = 0; i < settle_steps; ++i) sim.step();
    if (assets_.task->dropped(sim.object_state()) || sim.warnings().nan_resets > 0) continue;
    e.snapshot = sim.save();
    e.snapshot.time = 0;
    e.snapshot.steps = 0;
    e.feature = policy_state(sim, e.goal);
    run.entries.push_back(std::move(e));
  }
  run.sweep_size = static_cast<int>(run.entries.size());
  return run;
}

KnnPolicy ValueIteration::policy(const TrainingRun& run) const {
  KnnPolicy p;
  for (const TrainingEntry& e : run.entries) {
    if (e.visited) p.add(e.feature, e.value, e.action);
  }
  return p;
}

double ValueIteration::mean_value(const TrainingRun& run) {
  double sum = 0;
  int n = 0;
  for (const TrainingEntry& e : run.entries) {
    if (e.visited) {
      sum += e.value;
      ++n;
    }
  }
  return n ? sum / n : 0;
}

void ValueIteration::step(TrainingRun& run) {
  if (run.finished()) return;
  const auto t0 = std::chrono::steady_clock::now();
  const int i = run.next;
  const Task& task = *assets_.task;
  const KnnPolicy current = policy(run);

  RolloutSettings settings = setup_.rollout;
  settings.value = policy_value_function(current);
  OptimizerParams opt = setup_.optimizer;
  opt.max_generations = params_.generations;
  TrainingEntry& entry = run.entries[i];
  const ActionVector mean0 = current.size() ? current.action(entry.feature) : setup_.initial_action;

  // OPTIMIZE(s), warm-started in mean and (with the release block reset) in covariance.
  Eigen::MatrixXd covariance0;
  if (entry.covariance.size() == kActionSize * kActionSize) {
    covariance0 = entry.covariance;
    for (int r : release_coordinates()) {
      covariance0.row(r).setZero();
      covariance0.col(r).setZero();
      covariance0(r, r) = 1;
    }
  }
  const CycleOptimum optimum =
      optimize_cycle(pool_, setup_.basis, assets_.hand, entry.snapshot, entry.goal, mean0, opt,
                     settings, state_seed(run.seed, run.sweep, i), covariance0);
  const ActionVector& best = optimum.action;

  // s' = FORWARD_DYNAMICS_SIMULATION(s, a*): replay the best cycle to get its end state.
  Simulation& sim = pool_.simulation();
  const GaitPoses poses = decode_action(setup_.basis, assets_.hand, best);
  const RolloutResult replay = run_cycle(sim, entry.snapshot, entry.goal, poses, settings);
  const PolicyState next_feature = policy_state(sim, entry.goal);
  SimSnapshot next_snapshot = sim.save();
  next_snapshot.time = 0;
  next_snapshot.steps = 0;

  CurveRow row;
  row.sweep = run.sweep;
  row.index = i;
  row.objective = optimum.rollout.objective;
  row.error_before = replay.error_before;
  row.error_after = replay.error_after;
  row.evaluations = optimum.evaluations;

  if (replay.dropped && task.can_drop()) {
    // Paper §5.2: states whose optimised cycle loses the ball leave S.
    run.entries.erase(run.entries.begin() + i);
    --run.sweep_size;
  } else {
    const double reward = -task.error(replay.object_after, entry.goal);
    const double next_value = current.size() ? current.value(next_feature) : 0.0;
    entry.value = bellman_update(entry.value, entry.visited, reward, next_value, params_.gamma,
                                 params_.alpha);
    entry.visited = true;
    entry.action = best;
    entry.covariance = optimum.covariance * (kActionSize / optimum.covariance.trace());
    row.value = entry.value;
    // ISNOVEL(s'): far from every state already in S.
    double nearest = std::numeric_limits<double>::infinity();
    for (const TrainingEntry& e : run.entries)
      nearest = std::min(nearest, state_distance(e.feature, next_feature));
    if (!replay.dropped && nearest > params_.novelty_threshold &&
        static_cast<int>(run.entries.size()) < params_.max_states) {
      TrainingEntry added;
      added.snapshot = next_snapshot;
      added.goal = entry.goal;
      added.feature = next_feature;
      run.entries.push_back(std::move(added));
    }
    ++run.next;
  }
  row.states = static_cast<int>(run.entries.size());
  row.mean_value = mean_value(run);
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.curve.push_back(row);

  if (run.next >= run.sweep_size) {
    ++run.sweep;
    run.next = 0;
    run.sweep_size = static_cast<int>(run.entries.size());
  }
}

// ---- persistence ----

namespace {

template <class Vec>
std::vector<double> list(const Vec& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

void save_training_run(const std::string& path, const TrainingRun& run) {
  nlohmann::json entries = nlohmann::json::array();
  for (const TrainingEntry& e : run.entries) {
    entries.push_back({
        {"snapshot", snapshot_json(e.snapshot)},
        {"goal",
         {{"angle", e.goal.angle},
          {"rotation",
           {e.goal.rotation.w(), e.goal.rotation.x(), e.goal.rotation.y(), e.goal.rotation.z()}},
          {"offset", list(e.goal.offset)}}},
        {"feature", policy_state_json(e.feature)},
        {"visited", e.visited},
        {"value", e.value},
        {"action", list(e.action)},
        {"covariance", list(e.covariance)},
    });
  }
  nlohmann::json curve = nlohmann::json::array();
  for (const CurveRow& c : run.curve) {
    curve.push_back({c.sweep, c.index, c.states, c.value, c.mean_value, c.objective, c.error_before,
                     c.error_after, c.evaluations, c.seconds});
  }
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(run.asset_hash));
  const nlohmann::json doc = {{"format", "fingergait-training/2"},
                              {"task", run.task},
                              {"seed", run.seed},
                              {"sweeps", run.sweeps},
                              {"asset_hash", hash},
                              {"sweep", run.sweep},
                              {"next", run.next},
                              {"sweep_size", run.sweep_size},
                              {"entries", entries},
                              {"curve", curve}};
  write_file_atomically(path, doc.dump() + "\n");
}

TrainingRun load_training_run(const std::string& path) {
  const nlohmann::json doc = JsonReader::parse_file(path);
  const JsonReader root(doc, path);
  if (root.at("format").string() != "fingergait-training/2")
    root.at("format").fail("expected \"fingergait-training/2\"");
  TrainingRun run;
  run.task = root.at("task").string();
  if (!root.at("seed").raw().is_number_unsigned())
    root.at("seed").fail("expected an unsigned integer");
  run.seed = root.at("seed").raw().get<uint64_t>();
  run.sweeps = static_cast<int>(root.at("sweeps").integer_in(1, 1000));
  run.asset_hash = root.at("asset_hash").hex64();
  run.sweep = static_cast<int>(root.at("sweep").integer_in(0, 1000));
  const JsonReader entries = root.at("entries");
  for (size_t i = 0; i < entries.array_size(); ++i) {
    const JsonReader e = entries.at(i);
    TrainingEntry t;
    t.snapshot = snapshot_from_json(e.at("snapshot"));
    const JsonReader g = e.at("goal");
    t.goal.angle = g.at("angle").number();
    const auto gr = g.at("rotation").numbers<4>();
    t.goal.rotation = Eigen::Quaterniond(gr[0], gr[1], gr[2], gr[3]);
    t.goal.offset = g.at("offset").vector3();
    t.feature = policy_state_from_json(e.at("feature"));
    t.visited = e.at("visited").boolean();
    t.value = e.at("value").number();
    const auto a = e.at("action").numbers<kActionSize>();
    for (int j = 0; j < kActionSize; ++j) t.action[j] = a[j];
    const std::vector<double> c = e.at("covariance").number_list();
    if (!c.empty()) {
      if (c.size() != static_cast<size_t>(kActionSize * kActionSize))
        e.at("covariance").fail("expected 576 numbers or none");
      t.covariance = Eigen::Map<const Eigen::MatrixXd>(c.data(), kActionSize, kActionSize);
    }
    run.entries.push_back(std::move(t));
  }
  const int n = static_cast<int>(run.entries.size());
  run.sweep_size = static_cast<int>(root.at("sweep_size").integer_in(0, n));
  run.next = static_cast<int>(root.at("next").integer_in(0, std::max(0, run.sweep_size)));
  const JsonReader curve = root.at("curve");
  for (size_t i = 0; i < curve.array_size(); ++i) {
    const JsonReader c = curve.at(i);
    c.expect_array_size(10);
    CurveRow r;
    r.sweep = static_cast<int>(c.at(0).integer_in(0, 1000));
    r.index = static_cast<int>(c.at(1).integer_in(0, 1000000));
    r.states = static_cast<int>(c.at(2).integer_in(0, 1000000));
    r.value = c.at(3).number();
    r.mean_value = c.at(4).number();
    r.objective = c.at(5).number();
    r.error_before = c.at(6).number();
    r.error_after = c.at(7).number();
    r.evaluations = static_cast<int>(c.at(8).integer_in(0, 1000000000));
    r.seconds = c.at(9).number();
    run.curve.push_back(r);
  }
  return run;
}

std::string curve_csv(const TrainingRun& run) {
  std::string out =
      "sweep,index,states,value,mean_value,objective,error_before,error_after,evaluations,"
      "seconds\n";
  char buf[256];
  for (const CurveRow& c : run.curve) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.3f\n", c.sweep, c.index,
                  c.states, c.value, c.mean_value, c.objective, c.error_before, c.error_after,
                  c.evaluations, c.seconds);
    out += buf;
  }
  return out;
}

}  // namespace fg
