// Real-time methods of core/math must not allocate. This binary compiles the core/math sources
// itself with eigen_guard.hpp force-included (see tests/CMakeLists.txt); the include below is
// for readers and is a no-op (#pragma once).
#include "eigen_guard.hpp"  // EIGEN_RUNTIME_NO_MALLOC, before any Eigen include

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "core/math/forward_variable.hpp"
#include "core/math/gaussian.hpp"
#include "core/math/gmr.hpp"
#include "core/math/product_of_gaussians.hpp"

namespace mimic_test {
namespace {
int g_failures = 0;
std::string g_first_failure;
}  // namespace

void record_eigen_assert(const char* expression, const char* file, int line) noexcept {
  if (g_failures++ == 0) {
    g_first_failure = std::string(file) + ":" + std::to_string(line) + ": " + expression;
  }
}

}  // namespace mimic_test

namespace mimic::math {
namespace {

/// Forbids Eigen heap allocation for its lifetime, then checks none was attempted.
class NoMalloc {
 public:
  NoMalloc() : failures_before_(mimic_test::g_failures) {
    Eigen::internal::set_is_malloc_allowed(false);
  }
  ~NoMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
  int violations() const { return mimic_test::g_failures - failures_before_; }

 private:
  int failures_before_;
};

#define EXPECT_NO_EIGEN_MALLOC(guard) \
  EXPECT_EQ((guard).violations(), 0) << "first: " << mimic_test::g_first_failure

Eigen::MatrixXd random_spd(int d, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(d, d);
  for (int c = 0; c < d; ++c) {
    for (int r = 0; r < d; ++r) a(r, c) = normal(rng);
  }
  return a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(d, d);
}

std::vector<Gaussian> mixture(int K, int d, std::mt19937_64& rng) {
  std::vector<Gaussian> out;
  for (int k = 0; k < K; ++k) {
    out.push_back({Eigen::VectorXd::Constant(d, 0.3 * k), random_spd(d, rng)});
  }
  return out;
}

TEST(NoMalloc, TheGuardIsLive) {
  int violations = 0;
  {
    NoMalloc guard;
    Eigen::VectorXd v(64);  // a heap allocation: must be caught
    v.setZero();
    violations = guard.violations();
  }
  EXPECT_GE(violations, 1) << "EIGEN_RUNTIME_NO_MALLOC is not active in this binary";
}

TEST(NoMalloc, GaussianLogDensity) {
  std::mt19937_64 rng(1);
  const int d = 14;  // D = 7, the paper's largest synthetic case
  const GaussianDensity density(Eigen::VectorXd::Zero(d), random_spd(d, rng));
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(d, -1, 1);
  Eigen::VectorXd ws(d);
  double sum = 0;
  NoMalloc guard;
  sum += density.log_density(x, ws);
  sum += density.mahalanobis_squared(x, ws);
  sum += log_sum_exp(x);
  EXPECT_NO_EIGEN_MALLOC(guard);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(NoMalloc, ForwardStepSpatialWeightsAndFilter) {
  const int K = 6;
  const Eigen::MatrixXd a = Eigen::MatrixXd::Constant(K, K, 1.0 / K);
  Eigen::VectorXd h = Eigen::VectorXd::Constant(K, 1.0 / K), ws(3 * K), out(K);
  Eigen::VectorXd log_b = Eigen::VectorXd::LinSpaced(K, -3, -1);
  const Eigen::VectorXd log_priors = Eigen::VectorXd::Constant(K, -std::log(double(K)));
  ForwardFilter filter(Eigen::VectorXd::Unit(K, 0), a);
  NoMalloc guard;
  const ForwardStep s1 = forward_step(h, a, log_b, ws);
  const ForwardStep s2 = spatial_weights(log_priors, log_b, out);
  filter.reset();
  const auto u1 = filter.update(log_b);
  const auto u2 = filter.update(log_b);
  log_b.setConstant(-std::numeric_limits<double>::infinity());  // fallback path, also failing
  const auto u3 = filter.update(log_b);
  const ForwardStep s3 = spatial_weights(log_priors, log_b, out);
  const ForwardStep s4 = forward_step(h, a, log_b, ws);
  EXPECT_NO_EIGEN_MALLOC(guard);
  EXPECT_TRUE(s1.ok() && s2.ok() && u1.status == ForwardStatus::ok &&
              u2.status == ForwardStatus::ok);
  EXPECT_EQ(u3.status, ForwardStatus::underflow);
  EXPECT_FALSE(s3.ok());
  EXPECT_FALSE(s4.ok());
}

// The forward variable with explicit state durations (state_duration.hpp): the per-step
// transitions and the dwell times are computed in preallocated storage.
TEST(NoMalloc, ForwardFilterWithDurations) {
  const int K = 5;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(K, K);
  for (int i = 0; i + 1 < K; ++i) a(i, i) = 0.9, a(i, i + 1) = 0.1;
  a(K - 1, K - 1) = 1.0;
  ForwardFilter filter(Eigen::VectorXd::Unit(K, 0), a);
  filter.set_durations({Eigen::VectorXd::Constant(K, 0.1), Eigen::VectorXd::Constant(K, 0.03)});
  const Eigen::VectorXd log_b = Eigen::VectorXd::LinSpaced(K, -1, -3);
  NoMalloc guard;
  filter.reset();
  bool ok = true;
  for (int t = 0; t < 200; ++t) ok = ok && filter.update(log_b, 0.01).status == ForwardStatus::ok;
  EXPECT_NO_EIGEN_MALLOC(guard);
  EXPECT_TRUE(ok);
  EXPECT_GT(filter.h()(K - 1), 0.99);  // the durations pushed the mass to the last state
}

TEST(NoMalloc, GmrInputLogDensitiesAndPredict) {
  std::mt19937_64 rng(2);
  const int D = 7, K = 5;
  std::vector<int> x_dims, v_dims;
  for (int i = 0; i < D; ++i) {
    x_dims.push_back(i);
    v_dims.push_back(D + i);
  }
  const auto components = mixture(K, 2 * D, rng);
  const Gmr velocity(components, x_dims, v_dims);
  const Gmr spread(components, v_dims, x_dims, GmrOptions{.include_mean_spread = true});
  GmrWorkspace ws = velocity.make_workspace();
  GmrWorkspace ws_spread = spread.make_workspace();
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(D, 0, 1);
  Eigen::VectorXd log_b(K), h(K), mean(D);
  Eigen::MatrixXd cov(D, D);
  const Eigen::VectorXd log_priors = Eigen::VectorXd::Zero(K);
  NoMalloc guard;
  velocity.input_log_densities(x, log_b, ws);
  spatial_weights(log_priors, log_b, h);
  velocity.predict(x, h, mean, nullptr, ws);
  velocity.predict(x, h, mean, &cov, ws);
  spread.input_log_densities(x, log_b, ws_spread);
  spread.predict(x, h, mean, &cov, ws_spread);
  EXPECT_NO_EIGEN_MALLOC(guard);
  EXPECT_TRUE(mean.allFinite());
  EXPECT_TRUE(cov.allFinite());
}

TEST(NoMalloc, GaussianProductAccumulation) {
  std::mt19937_64 rng(3);
  const int d = 7;
  const auto factors = mixture(3, d, rng);
  GaussianProduct product(d);
  Eigen::VectorXd mean(d);
  Eigen::MatrixXd cov(d, d);
  NoMalloc guard;
  product.clear();
  bool ok = true;
  for (const auto& f : factors) ok = product.add(f.mean, f.covariance) && ok;
  ok = product.finish(mean, cov) && ok;
  EXPECT_NO_EIGEN_MALLOC(guard);
  EXPECT_TRUE(ok);
}

}  // namespace
}  // namespace mimic::math
