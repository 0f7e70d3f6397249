#include "policy/learning/cycle_optimizer.h"

#include "engine/json_reader.h"

namespace fg {

OptimizerParams load_optimizer_params(const TaskConfig& task) {
  const JsonReader root(task.document, task.source_file);
  const JsonReader o = root.at("optimizer");
  OptimizerParams p;
  p.lambda = static_cast<int>(o.at("lambda").integer_in(4, 10000));
  p.sigma = o.at("sigma").number_in(1e-6, 10);
  p.max_generations = static_cast<int>(o.at("max_generations").integer_in(1, 100000));
  p.stagnation_generations = static_cast<int>(o.at("stagnation_generations").integer_in(0, 100000));
  p.tol_fun = o.at("tol_fun").number_in(0, 1e6);
  const JsonReader poses = o.at("initial_poses");
  poses.expect_array_size(3);
  for (int i = 0; i < 3; ++i) p.initial_poses[i] = poses.at(i).string();
  return p;
}

CycleOptimum optimize_cycle(RolloutPool& pool, const PoseBasis& basis, const HandModel& hand,
                            const SimSnapshot& start, const Goal& goal, const ActionVector& mean0,
                            const OptimizerParams& params, const RolloutSettings& settings,
                            uint64_t seed, const Eigen::MatrixXd& covariance0,
                            const GenerationCallback& after_generation) {
  const CandidateScorer score = [&](const std::vector<GaitPoses>& candidates) {
    return pool.evaluate(start, goal, candidates, settings);
  };
  return optimize_cycle(score, basis, hand, mean0, params, seed, covariance0, after_generation);
}

CycleOptimum optimize_cycle(const CandidateScorer& score, const PoseBasis& basis,
                            const HandModel& hand, const ActionVector& mean0,
                            const OptimizerParams& params, uint64_t seed,
                            const Eigen::MatrixXd& covariance0,
                            const GenerationCallback& after_generation) {
  CmaesOptions options;
  options.lambda = params.lambda;
  options.sigma0 = params.sigma;
  options.seed = seed;
  options.max_generations = params.max_generations;
  options.stagnation_generations = params.stagnation_generations;
  options.tol_fun = params.tol_fun;
  options.tol_x = 1e-6;
  Cmaes cmaes(mean0, options);
  if (covariance0.size() > 0) cmaes.warm_start_covariance(covariance0);

  CycleOptimum best;
  best.rollout.objective = std::numeric_limits<double>::infinity();
  std::vector<GaitPoses> candidates;
  std::vector<double> fitness;
  while (!cmaes.should_stop()) {
    const std::vector<Eigen::VectorXd>& population = cmaes.ask();
    candidates.clear();
    for (const Eigen::VectorXd& x : population) candidates.push_back(decode_action(basis, hand, x));
    const std::vector<RolloutResult> results = score(candidates);
    fitness.clear();
    for (size_t i = 0; i < results.size(); ++i) {
      fitness.push_back(results[i].objective);
      // Strict < keeps the first of equal candidates, so the answer is independent of timing.
      if (results[i].objective < best.rollout.objective) {
        best.rollout = results[i];
        best.action = population[i];
      }
    }
    cmaes.tell(fitness);
    if (after_generation) {
      best.evaluations = static_cast<int>(cmaes.evaluations());
      best.generations = cmaes.generation();
      if (!after_generation(best)) break;
    }
  }
  best.evaluations = static_cast<int>(cmaes.evaluations());
  best.generations = cmaes.generation();
  best.stop = cmaes.stop_reason();
  best.covariance = cmaes.covariance();
  return best;
}

}  // namespace fg
