#include "policy/learning/cmaes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace fg {

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::kNone:
      return "none";
    case StopReason::kStopFitness:
      return "stop_fitness";
    case StopReason::kMaxGenerations:
      return "max_generations";
    case StopReason::kMaxEvaluations:
      return "max_evaluations";
    case StopReason::kTolFun:
      return "tol_fun";
    case StopReason::kTolX:
      return "tol_x";
    case StopReason::kStagnation:
      return "stagnation";
    case StopReason::kConditionCov:
      return "condition_cov";
    case StopReason::kNumerical:
      return "numerical";
  }
  return "unknown";
}

namespace {

CmaesParameters default_parameters(int n, int lambda_option) {
  CmaesParameters p;
  p.n = n;
  const double dn = n;
  // Eq. 48.
  p.lambda = lambda_option > 0 ? lambda_option : 4 + static_cast<int>(std::floor(3 * std::log(dn)));
  p.mu = p.lambda / 2;

  // Eq. 49, positive part only, normalised to sum 1 (Eq. 53 for the positive weights).
  p.weights.resize(p.mu);
  double sum = 0;
  for (int i = 0; i < p.mu; ++i) {
    p.weights[i] = std::log((p.lambda + 1) / 2.0) - std::log(i + 1.0);
    sum += p.weights[i];
  }
  double sum_sq = 0;
  for (double& w : p.weights) {
    w /= sum;
    sum_sq += w * w;
  }
  p.mu_eff = 1 / sum_sq;

  const double mu_eff = p.mu_eff;
  p.c_m = 1;  // Eq. 54.
  // Eq. 55.
  p.c_sigma = (mu_eff + 2) / (dn + mu_eff + 5);
  p.d_sigma = 1 + 2 * std::max(0.0, std::sqrt((mu_eff - 1) / (dn + 1)) - 1) + p.c_sigma;
  // Eq. 56.
  p.c_c = (4 + mu_eff / dn) / (dn + 4 + 2 * mu_eff / dn);
  // Eqs. 57 and 58 with alpha_cov = 2 (the current tutorial's c_mu, with the 1/4 term).
  const double alpha_cov = 2;
  p.c_1 = alpha_cov / ((dn + 1.3) * (dn + 1.3) + mu_eff);
  p.c_mu = std::min(1 - p.c_1, alpha_cov * (0.25 + mu_eff + 1 / mu_eff - 2) /
                                   ((dn + 2) * (dn + 2) + alpha_cov * mu_eff / 2));
  p.chi_n = std::sqrt(dn) * (1 - 1 / (4 * dn) + 1 / (21 * dn * dn));
  // The O(n^3) decomposition amortised to O(n^2) per generation, as the tutorial suggests;
  // C drifts by about (c_1 + c_mu) per generation, so B and D stay accurate enough.
  p.eigen_interval = std::max(1, static_cast<int>(std::floor(1 / (10 * dn * (p.c_1 + p.c_mu)))));
  p.tol_fun_window = 10 + static_cast<int>(std::ceil(30 * dn / p.lambda));
  return p;
}

}  // namespace

Cmaes::Cmaes(const Eigen::VectorXd& mean0, const CmaesOptions& options) : options_(options) {
  if (mean0.size() < 1) throw std::invalid_argument("Cmaes: empty start mean");
  if (!mean0.allFinite()) throw std::invalid_argument("Cmaes: non-finite start mean");
  if (!(options.sigma0 > 0) || !std::isfinite(options.sigma0)) {
    throw std::invalid_argument("Cmaes: sigma0 must be finite and > 0");
  }
  if (options.lambda < 0 || options.lambda == 1) {
    throw std::invalid_argument("Cmaes: lambda must be 0 (default) or >= 2, got " +
                                std::to_string(options.lambda));
  }
  const int n = static_cast<int>(mean0.size());
  params_ = default_parameters(n, options.lambda);

  mean_ = mean0;
  sigma_ = options.sigma0;
  c_ = Eigen::MatrixXd::Identity(n, n);
  b_ = Eigen::MatrixXd::Identity(n, n);
  d_ = Eigen::VectorXd::Ones(n);
  inv_sqrt_c_ = Eigen::MatrixXd::Identity(n, n);
  p_sigma_ = Eigen::VectorXd::Zero(n);
  p_c_ = Eigen::VectorXd::Zero(n);
  population_.assign(params_.lambda, Eigen::VectorXd::Zero(n));
  steps_.assign(params_.lambda, Eigen::VectorXd::Zero(n));
  best_x_ = mean0;
  best_history_.assign(params_.tol_fun_window, std::numeric_limits<double>::infinity());
  engine_.seed(options.seed);
}

// Box-Muller on the raw 64-bit engine output: std::normal_distribution differs between standard
// libraries, this does not (up to the platform's log/cos/sin).
double Cmaes::next_normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  constexpr double kTwoPow53 = 9007199254740992.0;
  constexpr double kPi = 3.14159265358979323846;
  // u1 in (0, 1] so that log(u1) is finite; u2 in [0, 1).
  const double u1 = (static_cast<double>(engine_() >> 11) + 1) / kTwoPow53;
  const double u2 = static_cast<double>(engine_() >> 11) / kTwoPow53;
  const double r = std::sqrt(-2 * std::log(u1));
  const double theta = 2 * kPi * u2;
  spare_normal_ = r * std::sin(theta);
  has_spare_normal_ = true;
  return r * std::cos(theta);
}

const std::vector<Eigen::VectorXd>& Cmaes::ask() {
  if (pending_) return population_;
  const int n = params_.n;
  Eigen::VectorXd z(n);
  for (int k = 0; k < params_.lambda; ++k) {
    for (int i = 0; i < n; ++i) z[i] = next_normal();  // Eq. 38.
    steps_[k].noalias() = b_ * d_.cwiseProduct(z);     // Eq. 39.
    population_[k] = mean_ + sigma_ * steps_[k];       // Eq. 40.
  }
  pending_ = true;
  return population_;
}

void Cmaes::tell(const std::vector<double>& fitness) {
  if (!pending_) throw std::logic_error("Cmaes::tell() called without a pending ask()");
  const int n = params_.n;
  const int lambda = params_.lambda;
  const int mu = params_.mu;
  if (static_cast<int>(fitness.size()) != lambda) {
    throw std::invalid_argument("Cmaes::tell(): expected " + std::to_string(lambda) +
                                " values, got " + std::to_string(fitness.size()));
  }
  pending_ = false;
  evaluations_ += lambda;

  // Non-finite values rank below every finite one and tie among themselves, so NaN never enters
  // a comparison; the stable sort breaks ties by index, which keeps runs reproducible.
  std::vector<int> order(lambda);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&fitness](int a, int b) {
    const bool finite_a = std::isfinite(fitness[a]);
    const bool finite_b = std::isfinite(fitness[b]);
    if (finite_a != finite_b) return finite_a;
    return finite_a && fitness[a] < fitness[b];
  });
  const double generation_best = fitness[order[0]];
  const bool improved = std::isfinite(generation_best) && generation_best < best_f_;
  if (improved) {
    best_f_ = generation_best;
    best_x_ = population_[order[0]];
  }

  // Eqs. 41-42. Only the steps y_k enter: they are finite whatever the fitness was.
  Eigen::VectorXd y_w = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < mu; ++i) y_w += params_.weights[i] * steps_[order[i]];
  mean_ += params_.c_m * sigma_ * y_w;

  // Eq. 43, with the C^(-1/2) of the distribution that generated this population.
  const double c_sigma = params_.c_sigma;
  p_sigma_ = (1 - c_sigma) * p_sigma_ +
             std::sqrt(c_sigma * (2 - c_sigma) * params_.mu_eff) * (inv_sqrt_c_ * y_w);
  const double p_sigma_norm = p_sigma_.norm();

  // h_sigma stalls p_c while ||p_sigma|| is large, i.e. while sigma is still growing quickly, so
  // that C does not lengthen along the path too fast (Appendix A, after Eq. 47).
  const double bias = 1 - std::pow(1 - c_sigma, 2.0 * (generation_ + 1));
  const bool h_sigma = p_sigma_norm / std::sqrt(bias) < (1.4 + 2.0 / (n + 1)) * params_.chi_n;

  // Eq. 45.
  const double c_c = params_.c_c;
  if (h_sigma) {
    p_c_ = (1 - c_c) * p_c_ + std::sqrt(c_c * (2 - c_c) * params_.mu_eff) * y_w;
  } else {
    p_c_ *= 1 - c_c;
  }

  // Eq. 47 with positive weights only: w_i° = w_i (Eq. 46) and sum w_j = 1.
  const double c_1 = params_.c_1;
  const double c_mu = params_.c_mu;
  const double delta_h = h_sigma ? 0.0 : c_c * (2 - c_c);
  Eigen::MatrixXd weighted_steps(n, mu);
  Eigen::MatrixXd selected_steps(n, mu);
  for (int i = 0; i < mu; ++i) {
    selected_steps.col(i) = steps_[order[i]];
    weighted_steps.col(i) = params_.weights[i] * steps_[order[i]];
  }
  Eigen::MatrixXd rank_mu = weighted_steps * selected_steps.transpose();
  c_ = (1 + c_1 * delta_h - c_1 - c_mu) * c_ + c_1 * (p_c_ * p_c_.transpose()) + c_mu * rank_mu;
  // The product's rounding need not be symmetric; mirror the upper triangle so C stays exactly
  // symmetric (the eigensolver reads one triangle, and reset_covariance_block relies on it).
  for (int j = 0; j < n; ++j) {
    for (int i = j + 1; i < n; ++i) c_(i, j) = c_(j, i);
  }

  // Eq. 44.
  sigma_ *= std::exp((c_sigma / params_.d_sigma) * (p_sigma_norm / params_.chi_n - 1));

  ++generation_;
  if (improved) last_improvement_generation_ = generation_;
  best_history_[(generation_ - 1) % params_.tol_fun_window] = generation_best;

  if (eigen_stale_ || generation_ - eigen_generation_ >= params_.eigen_interval) {
    update_eigensystem();
  }
  update_stop_reason(fitness);
}

void Cmaes::update_eigensystem() {
  eigen_stale_ = false;
  eigen_generation_ = generation_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(c_);
  if (solver.info() != Eigen::Success || !solver.eigenvalues().allFinite() ||
      solver.eigenvalues().minCoeff() <= 0) {
    // Keep sampling from the last valid decomposition; the caller sees the stop.
    if (stop_reason_ == StopReason::kNone) stop_reason_ = StopReason::kNumerical;
    return;
  }
  b_ = solver.eigenvectors();
  d_ = solver.eigenvalues().cwiseSqrt();
  inv_sqrt_c_ = b_ * d_.cwiseInverse().asDiagonal() * b_.transpose();
  const double condition = solver.eigenvalues().maxCoeff() / solver.eigenvalues().minCoeff();
  if (options_.max_condition > 0 && condition > options_.max_condition &&
      stop_reason_ == StopReason::kNone) {
    stop_reason_ = StopReason::kConditionCov;
  }
}

void Cmaes::update_stop_reason(const std::vector<double>& fitness) {
  if (stop_reason_ != StopReason::kNone) return;
  const CmaesOptions& o = options_;
  if (best_f_ <= o.stop_fitness) {
    stop_reason_ = StopReason::kStopFitness;
    return;
  }
  if (o.max_generations > 0 && generation_ >= o.max_generations) {
    stop_reason_ = StopReason::kMaxGenerations;
    return;
  }
  if (o.max_evaluations > 0 && evaluations_ >= o.max_evaluations) {
    stop_reason_ = StopReason::kMaxEvaluations;
    return;
  }
  // TolFun (Appendix B): a full window of recent bests plus this generation; any non-finite
  // value makes the range infinite, so an undefined landscape never looks flat.
  if (o.tol_fun > 0 && generation_ >= params_.tol_fun_window) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    bool finite = true;
    auto include = [&](double f) {
      finite = finite && std::isfinite(f);
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    };
    for (double f : best_history_) include(f);
    for (double f : fitness) include(f);
    if (finite && hi - lo < o.tol_fun) {
      stop_reason_ = StopReason::kTolFun;
      return;
    }
  }
  // TolX (Appendix B): both the distribution and the recent steps (p_c) are below tol_x.
  if (o.tol_x > 0) {
    const double spread = c_.diagonal().cwiseSqrt().cwiseMax(p_c_.cwiseAbs()).maxCoeff();
    if (sigma_ * spread < o.tol_x) {
      stop_reason_ = StopReason::kTolX;
      return;
    }
  }
  if (o.stagnation_generations > 0 &&
      generation_ - last_improvement_generation_ >= o.stagnation_generations) {
    stop_reason_ = StopReason::kStagnation;
    return;
  }
}

void Cmaes::warm_start_covariance(const Eigen::MatrixXd& covariance) {
  const int n = params_.n;
  if (generation_ > 0 || pending_)
    throw std::logic_error("Cmaes::warm_start_covariance: only before the first ask()");
  if (covariance.rows() != n || covariance.cols() != n || !covariance.allFinite()) {
    throw std::invalid_argument("Cmaes::warm_start_covariance: expected a finite " +
                                std::to_string(n) + "x" + std::to_string(n) + " matrix");
  }
  Eigen::MatrixXd c = covariance;
  for (int j = 0; j < n; ++j) {
    for (int i = j + 1; i < n; ++i) c(i, j) = c(j, i);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> check(c, Eigen::EigenvaluesOnly);
  if (check.info() != Eigen::Success || !(check.eigenvalues().minCoeff() > 0)) {
    throw std::invalid_argument("Cmaes::warm_start_covariance: matrix is not positive definite");
  }
  c_ = c;
  update_eigensystem();
}

void Cmaes::reset_covariance_block(const std::vector<int>& coordinates) {
  const int n = params_.n;
  for (int i : coordinates) {
    if (i < 0 || i >= n) {
      throw std::out_of_range("Cmaes::reset_covariance_block: coordinate " + std::to_string(i) +
                              " outside [0, " + std::to_string(n) + ")");
    }
  }
  // p_sigma is left alone: it lives in the whitened space of the whole C, has no per-coordinate
  // meaning, and CSA forgets it within ~1/c_sigma generations anyway.
  for (int i : coordinates) {
    c_.row(i).setZero();
    c_.col(i).setZero();
  }
  for (int i : coordinates) {
    c_(i, i) = 1;
    p_c_[i] = 0;
  }
  // A pending population was drawn from the old decomposition and tell() needs the matching
  // C^(-1/2), so the refresh then waits for the end of that tell().
  eigen_stale_ = true;
  if (!pending_) update_eigensystem();
}

CmaesResult minimize(const std::function<double(const Eigen::VectorXd&)>& f,
                     const Eigen::VectorXd& x0, const CmaesOptions& options) {
  Cmaes es(x0, options);
  std::vector<double> values;
  while (!es.should_stop()) {
    const std::vector<Eigen::VectorXd>& population = es.ask();
    values.resize(population.size());
    for (size_t k = 0; k < population.size(); ++k) values[k] = f(population[k]);
    es.tell(values);
  }
  CmaesResult result;
  result.best_x = es.best_x();
  result.best_f = es.best_f();
  result.generations = es.generation();
  result.evaluations = es.evaluations();
  result.stop_reason = es.stop_reason();
  return result;
}

}  // namespace fg
