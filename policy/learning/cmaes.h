#pragma once
// CMA-ES (covariance matrix adaptation evolution strategy) with an ask-tell interface.
//
// Follows N. Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772 (the
// (mu/mu_w, lambda)-CMA-ES of its Appendix A, positive recombination weights only, i.e. without
// the optional active update). Equation numbers in comments refer to that tutorial.
//
// Typical use, evaluating the population in parallel:
//   fg::Cmaes es(x0, options);
//   while (!es.should_stop()) {
//     const auto& population = es.ask();
//     std::vector<double> f(population.size());
//     parallel_for(i) f[i] = objective(population[i]);
//     es.tell(f);
//   }
//   use(es.best_x(), es.best_f(), es.stop_reason());
//
// A run is a pure function of (mean0, options): the sampler is seeded from options.seed and uses
// no std::*_distribution, so a seed replays bitwise on the same build and platform.

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace fg {

/// Why a run stopped; kNone while it may continue.
enum class StopReason {
  kNone,
  kStopFitness,     // best_f() <= options.stop_fitness.
  kMaxGenerations,  // generation() reached options.max_generations.
  kMaxEvaluations,  // evaluations() reached options.max_evaluations.
  kTolFun,          // Recent best values and the current population span < tol_fun.
  kTolX,            // sigma * max_i(max(sqrt(C_ii), |p_c,i|)) < tol_x.
  kStagnation,      // best_f() not improved for stagnation_generations generations.
  kConditionCov,    // Condition number of C exceeds max_condition.
  kNumerical,       // C lost positive definiteness or became non-finite.
};

/// Returns a short, stable name for a stop reason ("tol_x", ...), for logs.
const char* stop_reason_name(StopReason reason);

/// Run settings. Any stopping threshold <= 0 disables that rule (stop_fitness: -inf disables).
struct CmaesOptions {
  /// Population size; 0 selects the default 4 + floor(3 ln n) (Eq. 48). Must be >= 2 otherwise.
  int lambda = 0;
  /// Initial step size sigma^(0); C starts as the identity, so this is the per-coordinate std.
  double sigma0 = 0.3;
  /// Seed of the sampler; the same seed and inputs give a bitwise-identical run.
  uint64_t seed = 1;
  /// Stop after this many generations (tell() calls).
  int max_generations = 1000;
  /// Stop once this many candidates were evaluated (checked after each generation).
  int64_t max_evaluations = 0;
  /// Stop as soon as best_f() <= stop_fitness (a target value).
  double stop_fitness = -std::numeric_limits<double>::infinity();
  /// Stop when the best values of the last 10 + ceil(30 n / lambda) generations and all values of
  /// the current generation lie within a range < tol_fun (tutorial, Appendix B, TolFun).
  double tol_fun = 1e-12;
  /// Stop when sigma * max_i(max(sqrt(C_ii), |p_c,i|)) < tol_x (absolute, Appendix B, TolX).
  double tol_x = 1e-12;
  /// Stop when best_f() has not strictly improved during this many generations.
  int stagnation_generations = 0;
  /// Stop when cond(C) = max eig / min eig exceeds this (Appendix B, ConditionCov).
  double max_condition = 1e14;
};

/// Strategy parameters derived from n and lambda with the tutorial's defaults (Table 1).
struct CmaesParameters {
  int n = 0;                    // Dimension.
  int lambda = 0;               // Population size (Eq. 48).
  int mu = 0;                   // Number of parents, floor(lambda / 2).
  std::vector<double> weights;  // mu positive weights, sum 1 (Eqs. 49, 53).
  double mu_eff = 0;            // Variance effective selection mass, 1 / sum w_i^2.
  double c_m = 1;               // Learning rate of the mean (Eq. 54).
  double c_sigma = 0;           // Cumulation constant of p_sigma (Eq. 55).
  double d_sigma = 0;           // Damping of the step size (Eq. 55).
  double c_c = 0;               // Cumulation constant of p_c (Eq. 56).
  double c_1 = 0;               // Rank-one learning rate (Eq. 57).
  double c_mu = 0;              // Rank-mu learning rate (Eq. 58).
  double chi_n = 0;             // E||N(0, I)|| ~ sqrt(n) (1 - 1/(4n) + 1/(21 n^2)).
  int eigen_interval = 1;       // Generations between decompositions, 1/(10 n (c_1 + c_mu)).
  int tol_fun_window = 0;       // Generations of best values compared by TolFun.
};

/// Ask-tell CMA-ES minimiser. Not thread-safe; evaluate the population in parallel outside it.
class Cmaes {
 public:
  /// Starts at mean0 (warm start) with C = I and sigma = options.sigma0; throws
  /// std::invalid_argument on an empty or non-finite mean0, sigma0 <= 0 or lambda == 1.
  Cmaes(const Eigen::VectorXd& mean0, const CmaesOptions& options);

  /// Returns lambda candidates to evaluate; repeated calls before tell() return the same ones.
  const std::vector<Eigen::VectorXd>& ask();
  /// Reports the values of the asked candidates (same order) and updates the distribution;
  /// NaN and +-inf rank below every finite value. Throws std::logic_error without a prior ask()
  /// and std::invalid_argument if fitness.size() != lambda.
  void tell(const std::vector<double>& fitness);
  /// Returns true once any stopping rule fired after a tell().
  bool should_stop() const { return stop_reason_ != StopReason::kNone; }
  /// Returns the first stopping rule that fired, or kNone.
  StopReason stop_reason() const { return stop_reason_; }

  /// Resets the covariance of the given coordinates to the initial identity scaling: for each i in
  /// coordinates, C(i,j) = C(j,i) = 0 for j != i, C(i,i) = 1 and p_c(i) = 0. Other entries of C,
  /// p_sigma, sigma and the mean are kept. Throws std::out_of_range on a bad index.
  void reset_covariance_block(const std::vector<int>& coordinates);

  /// Replaces C = I by `covariance` (symmetric positive definite, n x n) before the first ask(),
  /// so a search can resume the shape an earlier search at the same state learned. Throws
  /// std::logic_error after the first ask() and std::invalid_argument on a bad matrix.
  void warm_start_covariance(const Eigen::MatrixXd& covariance);

  /// Returns the best candidate with a finite value seen so far (mean0 before any finite value).
  const Eigen::VectorXd& best_x() const { return best_x_; }
  /// Returns the best finite value seen so far (+inf before any).
  double best_f() const { return best_f_; }
  /// Returns the current distribution mean m.
  const Eigen::VectorXd& mean() const { return mean_; }
  /// Returns the current step size sigma.
  double sigma() const { return sigma_; }
  /// Returns the current covariance matrix C (exactly symmetric).
  const Eigen::MatrixXd& covariance() const { return c_; }
  /// Returns the eigenvectors B of C (columns) that the sampler currently uses.
  const Eigen::MatrixXd& eigenvectors() const { return b_; }
  /// Returns D, the square roots of the eigenvalues of C matching eigenvectors().
  const Eigen::VectorXd& axis_lengths() const { return d_; }
  /// Returns the evolution path p_c of the rank-one update.
  const Eigen::VectorXd& path_c() const { return p_c_; }
  /// Returns the conjugate evolution path p_sigma of step-size control.
  const Eigen::VectorXd& path_sigma() const { return p_sigma_; }
  /// Returns the number of completed generations (tell() calls).
  int generation() const { return generation_; }
  /// Returns the number of candidates told so far.
  int64_t evaluations() const { return evaluations_; }
  /// Returns the strategy parameters in use.
  const CmaesParameters& parameters() const { return params_; }
  /// Returns the options the run was created with.
  const CmaesOptions& options() const { return options_; }

 private:
  double next_normal();
  void update_eigensystem();
  void update_stop_reason(const std::vector<double>& fitness);

  CmaesOptions options_;
  CmaesParameters params_;

  Eigen::VectorXd mean_;
  double sigma_;
  Eigen::MatrixXd c_;
  Eigen::MatrixXd b_;           // Eigenvectors of C, columns.
  Eigen::VectorXd d_;           // Square roots of the eigenvalues of C.
  Eigen::MatrixXd inv_sqrt_c_;  // C^(-1/2) = B D^-1 B^T.
  Eigen::VectorXd p_sigma_;
  Eigen::VectorXd p_c_;
  int eigen_generation_ = 0;  // Generation of the last decomposition.
  bool eigen_stale_ = false;  // Forces a decomposition (after reset_covariance_block).

  std::vector<Eigen::VectorXd> population_;  // x_k (Eq. 40).
  std::vector<Eigen::VectorXd> steps_;       // y_k = (x_k - m) / sigma (Eq. 39).
  bool pending_ = false;                     // ask() called, tell() not yet.

  Eigen::VectorXd best_x_;
  double best_f_ = std::numeric_limits<double>::infinity();
  int last_improvement_generation_ = 0;
  std::vector<double> best_history_;  // Ring buffer of per-generation best finite values.

  int generation_ = 0;
  int64_t evaluations_ = 0;
  StopReason stop_reason_ = StopReason::kNone;

  std::mt19937_64 engine_;
  bool has_spare_normal_ = false;
  double spare_normal_ = 0;
};

/// Result of minimize().
struct CmaesResult {
  Eigen::VectorXd best_x;
  double best_f = std::numeric_limits<double>::infinity();
  int generations = 0;
  int64_t evaluations = 0;
  StopReason stop_reason = StopReason::kNone;
};

/// Minimises f from x0 by looping ask / evaluate serially / tell until a stopping rule fires.
CmaesResult minimize(const std::function<double(const Eigen::VectorXd&)>& f,
                     const Eigen::VectorXd& x0, const CmaesOptions& options);

}  // namespace fg
