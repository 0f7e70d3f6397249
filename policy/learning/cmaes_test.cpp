#include "policy/learning/cmaes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <vector>

namespace fg {
namespace {

using Objective = std::function<double(const Eigen::VectorXd&)>;

double Sphere(const Eigen::VectorXd& x) { return x.squaredNorm(); }

// Axis-parallel ellipsoid with condition number 1e6.
double Ellipsoid(const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  double f = 0;
  for (int i = 0; i < n; ++i) f += std::pow(10.0, 6.0 * i / (n - 1)) * x[i] * x[i];
  return f;
}

double Rosenbrock(const Eigen::VectorXd& x) {
  double f = 0;
  for (int i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    const double b = 1 - x[i];
    f += 100 * a * a + b * b;
  }
  return f;
}

// Every coordinate correlated with every other one: Hessian I + 1e3 * 1 1^T.
double Correlated(const Eigen::VectorXd& x) {
  const double s = x.sum();
  return x.squaredNorm() + 1e3 * s * s;
}

bool BitwiseEqual(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

bool BitwiseEqual(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// Relative distance between C and B D^2 B^T, the decomposition the sampler uses.
double ReconstructionError(const Cmaes& es) {
  const Eigen::MatrixXd& B = es.eigenvectors();
  const Eigen::VectorXd d2 = es.axis_lengths().cwiseAbs2();
  return (B * d2.asDiagonal() * B.transpose() - es.covariance()).norm() / es.covariance().norm();
}

// Runs minimize() only against the target and a generation cap, so the evaluation count is the
// cost of reaching the target and nothing else.
CmaesResult RunToTarget(const Objective& f, const Eigen::VectorXd& x0, uint64_t seed,
                        double target) {
  CmaesOptions options;
  options.sigma0 = 0.5;
  options.seed = seed;
  options.max_generations = 20000;
  options.stop_fitness = target;
  options.tol_fun = 0;
  options.tol_x = 0;
  options.max_condition = 0;
  return minimize(f, x0, options);
}

// Checks that all 15 seeds reach the target and that the median cost is within 1.2x of the
// peer CMA-ES figure measured on this machine.
void CheckBenchmark(const char* name, const Objective& f, const Eigen::VectorXd& x0, double target,
                    double peer_median) {
  std::vector<int64_t> evaluations;
  for (uint64_t seed = 1; seed <= 15; ++seed) {
    const CmaesResult r = RunToTarget(f, x0, seed, target);
    EXPECT_EQ(r.stop_reason, StopReason::kStopFitness)
        << name << " seed " << seed << " stopped by " << stop_reason_name(r.stop_reason)
        << " at f = " << r.best_f;
    EXPECT_LE(r.best_f, target) << name << " seed " << seed;
    evaluations.push_back(r.evaluations);
  }
  std::vector<int64_t> sorted = evaluations;
  std::sort(sorted.begin(), sorted.end());
  const int64_t median = sorted[sorted.size() / 2];
  std::cout << "[ median   ] " << name << ": " << median << " evaluations (peer " << peer_median
            << ", bar " << 1.2 * peer_median << "; min " << sorted.front() << ", max "
            << sorted.back() << ")" << std::endl;
  EXPECT_LE(median, 1.2 * peer_median) << name;
}

TEST(CmaesParametersTest, TutorialDefaultsForTenDimensions) {
  Cmaes es(Eigen::VectorXd::Ones(10), CmaesOptions{});
  const CmaesParameters& p = es.parameters();
  EXPECT_EQ(p.lambda, 10);
  EXPECT_EQ(p.mu, 5);
  ASSERT_EQ(p.weights.size(), 5u);
  double sum = 0;
  for (size_t i = 0; i < p.weights.size(); ++i) {
    sum += p.weights[i];
    if (i > 0) {
      EXPECT_LT(p.weights[i], p.weights[i - 1]);
    }
    EXPECT_GT(p.weights[i], 0);
  }
  EXPECT_NEAR(sum, 1, 1e-15);
  EXPECT_NEAR(p.mu_eff, 3.1672, 1e-4);
  EXPECT_NEAR(p.c_sigma, (p.mu_eff + 2) / (10 + p.mu_eff + 5), 1e-15);
  EXPECT_NEAR(p.c_1, 2 / (11.3 * 11.3 + p.mu_eff), 1e-15);
  EXPECT_NEAR(p.chi_n, 3.0847, 1e-4);
  EXPECT_EQ(p.eigen_interval, 1);
  EXPECT_EQ(p.tol_fun_window, 40);
}

TEST(CmaesParametersTest, DecompositionIsLazyInHighDimension) {
  Cmaes es(Eigen::VectorXd::Ones(200), CmaesOptions{});
  EXPECT_EQ(es.parameters().eigen_interval, 2);
  const double f0 = Sphere(es.mean());
  int stale = 0;
  int fresh = 0;
  for (int g = 0; g < 60; ++g) {
    std::vector<double> f;
    for (const auto& x : es.ask()) f.push_back(Sphere(x));
    es.tell(f);
    const double error = ReconstructionError(es);
    stale += error > 1e-8;
    fresh += error < 1e-12;
  }
  EXPECT_EQ(stale, 30);
  EXPECT_EQ(fresh, 30);
  // Sampling from a B, D one generation old must still make progress.
  EXPECT_LT(Sphere(es.mean()), 0.8 * f0);
}

TEST(CmaesBenchmarkTest, Sphere10D) {
  CheckBenchmark("sphere", Sphere, Eigen::VectorXd::Ones(10), 1e-10, 1642);
}

TEST(CmaesBenchmarkTest, Ellipsoid10D) {
  CheckBenchmark("ellipsoid", Ellipsoid, Eigen::VectorXd::Ones(10), 1e-10, 5984);
}

TEST(CmaesBenchmarkTest, Rosenbrock10D) {
  CheckBenchmark("rosenbrock", Rosenbrock, Eigen::VectorXd::Zero(10), 1e-8, 5912);
}

// Runs `generations` generations and returns every sampled population in order.
std::vector<std::vector<Eigen::VectorXd>> Trace(Cmaes& es, const Objective& f, int generations) {
  std::vector<std::vector<Eigen::VectorXd>> trace;
  for (int g = 0; g < generations && !es.should_stop(); ++g) {
    trace.push_back(es.ask());
    std::vector<double> values;
    for (const auto& x : trace.back()) values.push_back(f(x));
    es.tell(values);
  }
  return trace;
}

TEST(CmaesDeterminismTest, SameSeedReplaysBitwise) {
  CmaesOptions options;
  options.sigma0 = 0.5;
  options.seed = 42;
  options.max_generations = 300;
  Cmaes a(Eigen::VectorXd::Zero(10), options);
  Cmaes b(Eigen::VectorXd::Zero(10), options);
  const auto trace_a = Trace(a, Rosenbrock, 300);
  const auto trace_b = Trace(b, Rosenbrock, 300);
  ASSERT_EQ(trace_a.size(), trace_b.size());
  for (size_t g = 0; g < trace_a.size(); ++g) {
    ASSERT_EQ(trace_a[g].size(), trace_b[g].size());
    for (size_t k = 0; k < trace_a[g].size(); ++k) {
      ASSERT_TRUE(BitwiseEqual(trace_a[g][k], trace_b[g][k])) << "generation " << g << " k " << k;
    }
  }
  EXPECT_TRUE(BitwiseEqual(a.best_x(), b.best_x()));
  EXPECT_TRUE(BitwiseEqual(a.mean(), b.mean()));
  EXPECT_TRUE(BitwiseEqual(a.best_f(), b.best_f()));
  EXPECT_TRUE(BitwiseEqual(a.sigma(), b.sigma()));
  EXPECT_EQ(a.stop_reason(), b.stop_reason());
}

TEST(CmaesDeterminismTest, MinimizeReplaysBitwise) {
  CmaesOptions options;
  options.sigma0 = 0.5;
  options.seed = 3;
  options.stop_fitness = 1e-10;
  const CmaesResult a = minimize(Ellipsoid, Eigen::VectorXd::Ones(10), options);
  const CmaesResult b = minimize(Ellipsoid, Eigen::VectorXd::Ones(10), options);
  EXPECT_TRUE(BitwiseEqual(a.best_x, b.best_x));
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(CmaesDeterminismTest, DifferentSeedsDiffer) {
  CmaesOptions options;
  options.seed = 1;
  Cmaes a(Eigen::VectorXd::Zero(10), options);
  options.seed = 2;
  Cmaes b(Eigen::VectorXd::Zero(10), options);
  const auto trace_a = Trace(a, Sphere, 20);
  const auto trace_b = Trace(b, Sphere, 20);
  EXPECT_FALSE(BitwiseEqual(trace_a[0][0], trace_b[0][0]));
  EXPECT_FALSE(BitwiseEqual(a.mean(), b.mean()));
}

TEST(CmaesAskTellTest, AskIsIdempotentUntilTell) {
  Cmaes es(Eigen::VectorXd::Ones(4), CmaesOptions{});
  const std::vector<Eigen::VectorXd> first = es.ask();
  const std::vector<Eigen::VectorXd>& again = es.ask();
  ASSERT_EQ(first.size(), again.size());
  for (size_t k = 0; k < first.size(); ++k) EXPECT_TRUE(BitwiseEqual(first[k], again[k]));
  es.tell(std::vector<double>(first.size(), 1.0));
  EXPECT_FALSE(BitwiseEqual(first[0], es.ask()[0]));
  EXPECT_EQ(es.generation(), 1);
  EXPECT_EQ(es.evaluations(), static_cast<int64_t>(first.size()));
}

TEST(CmaesAskTellTest, RejectsMisuse) {
  CmaesOptions options;
  EXPECT_THROW(Cmaes(Eigen::VectorXd(), options), std::invalid_argument);
  options.lambda = 1;
  EXPECT_THROW(Cmaes(Eigen::VectorXd::Ones(3), options), std::invalid_argument);
  options.lambda = 0;
  options.sigma0 = 0;
  EXPECT_THROW(Cmaes(Eigen::VectorXd::Ones(3), options), std::invalid_argument);
  options.sigma0 = 0.3;
  Cmaes es(Eigen::VectorXd::Ones(3), options);
  EXPECT_THROW(es.tell(std::vector<double>(es.parameters().lambda, 0.0)), std::logic_error);
  es.ask();
  EXPECT_THROW(es.tell({1.0}), std::invalid_argument);
  EXPECT_THROW(es.reset_covariance_block({3}), std::out_of_range);
  EXPECT_THROW(es.reset_covariance_block({-1}), std::out_of_range);
}

TEST(CmaesAskTellTest, WarmStartAndCustomLambda) {
  CmaesOptions options;
  options.lambda = 24;
  options.sigma0 = 1e-3;
  Eigen::VectorXd x0(3);
  x0 << 5, -2, 7;
  Cmaes es(x0, options);
  EXPECT_EQ(es.parameters().lambda, 24);
  EXPECT_EQ(es.parameters().mu, 12);
  const auto& pop = es.ask();
  ASSERT_EQ(pop.size(), 24u);
  for (const auto& x : pop) EXPECT_LT((x - x0).norm(), 0.1);
}

TEST(CmaesResetTest, ResetsBlockKeepsRestAndStillConverges) {
  const int n = 6;
  CmaesOptions options;
  options.sigma0 = 0.5;
  options.seed = 11;
  options.max_generations = 5000;
  options.stop_fitness = 1e-10;
  Cmaes es(Eigen::VectorXd::Ones(n), options);
  Trace(es, Correlated, 40);
  ASSERT_FALSE(es.should_stop());

  const Eigen::MatrixXd before = es.covariance();
  const Eigen::VectorXd p_c_before = es.path_c();
  // The block must have been correlated, or the reset would prove nothing.
  ASSERT_GT(std::abs(before(0, 2)), 1e-3 * std::sqrt(before(0, 0) * before(2, 2)));
  ASSERT_NE(before(2, 2), 1.0);

  const std::vector<int> block = {2, 3};
  es.reset_covariance_block(block);
  const Eigen::MatrixXd& after = es.covariance();
  auto in_block = [&](int i) { return std::find(block.begin(), block.end(), i) != block.end(); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (in_block(i) || in_block(j)) {
        EXPECT_EQ(after(i, j), i == j ? 1.0 : 0.0) << i << "," << j;
      } else {
        EXPECT_TRUE(BitwiseEqual(after(i, j), before(i, j))) << i << "," << j;
      }
    }
    if (in_block(i)) {
      EXPECT_EQ(es.path_c()[i], 0.0);
    } else {
      EXPECT_TRUE(BitwiseEqual(es.path_c()[i], p_c_before[i]));
    }
  }

  // The sampler must already use the reset C, not wait for the next scheduled decomposition.
  EXPECT_LT(ReconstructionError(es), 1e-12);

  const int64_t evaluations_at_reset = es.evaluations();
  while (!es.should_stop()) {
    const auto& pop = es.ask();
    std::vector<double> f;
    for (const auto& x : pop) f.push_back(Correlated(x));
    es.tell(f);
  }
  EXPECT_EQ(es.stop_reason(), StopReason::kStopFitness);
  EXPECT_LE(es.best_f(), 1e-10);
  EXPECT_GT(es.evaluations(), evaluations_at_reset);
}

TEST(CmaesResetTest, ResetWhilePopulationPending) {
  CmaesOptions options;
  options.sigma0 = 0.5;
  options.stop_fitness = 1e-10;
  Cmaes es(Eigen::VectorXd::Ones(6), options);
  Trace(es, Correlated, 30);
  const auto& pop = es.ask();
  std::vector<double> f;
  for (const auto& x : pop) f.push_back(Correlated(x));
  es.reset_covariance_block({0, 5});
  EXPECT_EQ(es.covariance()(0, 0), 1.0);
  EXPECT_EQ(es.covariance()(0, 1), 0.0);
  // The pending population was drawn from the old decomposition; tell() must still see it.
  EXPECT_GT(ReconstructionError(es), 1e-6);
  es.tell(f);
  EXPECT_LT(ReconstructionError(es), 1e-12);
  while (!es.should_stop()) Trace(es, Correlated, 1);
  EXPECT_EQ(es.stop_reason(), StopReason::kStopFitness);
}

TEST(CmaesNonFiniteTest, NanAndInfDoNotBreakSphere) {
  CmaesOptions options;
  options.sigma0 = 0.5;
  options.seed = 5;
  options.max_generations = 5000;
  options.stop_fitness = 1e-10;
  Cmaes es(Eigen::VectorXd::Ones(10), options);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  int non_finite = 0;
  while (!es.should_stop()) {
    const auto& pop = es.ask();
    std::vector<double> f(pop.size());
    for (size_t k = 0; k < pop.size(); ++k) {
      // An undefined region around the start plus failures scattered over the population.
      if (pop[k][0] > 0.8) {
        f[k] = nan;
      } else if (k % 4 == 1) {
        f[k] = inf;
      } else if (k % 7 == 3) {
        f[k] = -inf;
      } else {
        f[k] = Sphere(pop[k]);
      }
      non_finite += !std::isfinite(f[k]);
    }
    es.tell(f);
    ASSERT_TRUE(es.mean().allFinite());
    ASSERT_TRUE(std::isfinite(es.sigma()));
  }
  EXPECT_GT(non_finite, 100);
  EXPECT_EQ(es.stop_reason(), StopReason::kStopFitness);
  EXPECT_LE(es.best_f(), 1e-10);
  EXPECT_TRUE(es.best_x().allFinite());
}

TEST(CmaesNonFiniteTest, AllNanGenerationsKeepStateFinite) {
  CmaesOptions options;
  options.max_generations = 50;
  Cmaes es(Eigen::VectorXd::Ones(5), options);
  for (int g = 0; g < 50; ++g) {
    es.ask();
    es.tell(std::vector<double>(es.parameters().lambda, std::nan("")));
  }
  EXPECT_TRUE(es.mean().allFinite());
  EXPECT_TRUE(es.covariance().allFinite());
  EXPECT_TRUE(std::isinf(es.best_f()));
  EXPECT_EQ(es.stop_reason(), StopReason::kMaxGenerations);
}

TEST(CmaesStopTest, MaxGenerations) {
  CmaesOptions options;
  options.max_generations = 5;
  const CmaesResult r = minimize(Sphere, Eigen::VectorXd::Ones(10), options);
  EXPECT_EQ(r.stop_reason, StopReason::kMaxGenerations);
  EXPECT_EQ(r.generations, 5);
  EXPECT_EQ(r.evaluations, 50);
}

TEST(CmaesStopTest, MaxEvaluations) {
  CmaesOptions options;
  options.max_evaluations = 95;
  const CmaesResult r = minimize(Sphere, Eigen::VectorXd::Ones(10), options);
  EXPECT_EQ(r.stop_reason, StopReason::kMaxEvaluations);
  EXPECT_EQ(r.evaluations, 100);
}

TEST(CmaesStopTest, StopFitness) {
  CmaesOptions options;
  options.stop_fitness = 1e-3;
  const CmaesResult r = minimize(Sphere, Eigen::VectorXd::Ones(10), options);
  EXPECT_EQ(r.stop_reason, StopReason::kStopFitness);
  EXPECT_LE(r.best_f, 1e-3);
  EXPECT_GT(r.best_f, 1e-6);
}

TEST(CmaesStopTest, TolFunOnFlatProblem) {
  CmaesOptions options;
  const CmaesResult r =
      minimize([](const Eigen::VectorXd&) { return 3.0; }, Eigen::VectorXd::Ones(10), options);
  EXPECT_EQ(r.stop_reason, StopReason::kTolFun);
  EXPECT_EQ(r.generations, 40);  // Needs a full window of 10 + ceil(30 n / lambda) generations.
}

TEST(CmaesStopTest, TolFunOnConvergedProblem) {
  CmaesOptions options;
  options.tol_fun = 1e-8;
  options.tol_x = 0;
  const CmaesResult r = minimize(Sphere, Eigen::VectorXd::Ones(10), options);
  EXPECT_EQ(r.stop_reason, StopReason::kTolFun);
  EXPECT_LT(r.best_f, 1e-8);
}

TEST(CmaesStopTest, TolXOnConvergedProblem) {
  CmaesOptions options;
  options.tol_fun = 0;
  options.tol_x = 1e-6;
  Cmaes es(Eigen::VectorXd::Ones(10), options);
  Trace(es, Sphere, 100000);
  EXPECT_EQ(es.stop_reason(), StopReason::kTolX);
  const double spread =
      es.covariance().diagonal().cwiseSqrt().cwiseMax(es.path_c().cwiseAbs()).maxCoeff();
  EXPECT_LT(es.sigma() * spread, 1e-6);
  EXPECT_LT(es.best_f(), 1e-9);
}

TEST(CmaesStopTest, StagnationOnFlatProblem) {
  CmaesOptions options;
  options.tol_fun = 0;
  options.stagnation_generations = 25;
  const CmaesResult r =
      minimize([](const Eigen::VectorXd&) { return 3.0; }, Eigen::VectorXd::Ones(10), options);
  EXPECT_EQ(r.stop_reason, StopReason::kStagnation);
  EXPECT_EQ(r.generations, 26);  // The first generation sets best_f, then 25 without progress.
}

TEST(CmaesStopTest, StopReasonNames) {
  EXPECT_STREQ(stop_reason_name(StopReason::kTolX), "tol_x");
  EXPECT_STREQ(stop_reason_name(StopReason::kNone), "none");
}

}  // namespace
}  // namespace fg
