// The scaled forward-backward in probability space (issue 13, item 3) against the log-space
// reference: the same likelihood, posteriors and transition counts to 1e-9 relative on random
// models, including sequences long and unlikely enough that plain probabilities underflow; the
// structural zeros of a left-right model stay exact; an outlier only an unreachable state
// explains falls back to the log space.
#include "core/math/forward_backward.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/core/math/test_support.hpp"

namespace mimic::math {
namespace {

struct Model {
  Eigen::VectorXd log_prior;
  Eigen::MatrixXd log_transition;
};

/// A random K-state model: ergodic, or left-right (Π = e_1, a_ij = 0 unless j in {i, i+1}).
Model random_model(int K, bool left_right, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.05, 1.0);
  Eigen::VectorXd prior(K);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(K, K);
  for (int i = 0; i < K; ++i) {
    prior(i) = left_right ? (i == 0 ? 1.0 : 0.0) : u(rng);
    for (int j = 0; j < K; ++j)
      if (!left_right || j == i || j == i + 1) a(i, j) = u(rng);
    a.row(i) /= a.row(i).sum();
  }
  prior /= prior.sum();
  return {prior.array().log(), a.array().log()};
}

/// log b_i(t): log densities of a d-dimensional Gaussian scale, -0.5 · (a squared distance)
/// - 20, so that Π_t b(t) underflows after a few dozen samples.
Eigen::MatrixXd random_log_b(int K, Eigen::Index T, std::mt19937_64& rng) {
  std::normal_distribution<double> z(0.0, 3.0);
  Eigen::MatrixXd log_b(K, T);
  for (Eigen::Index t = 0; t < T; ++t)
    for (int i = 0; i < K; ++i) log_b(i, t) = -0.5 * z(rng) * z(rng) - 20.0;
  return log_b;
}

void expect_equal(const ForwardBackwardResult& scaled, const ForwardBackwardResult& log,
                  const std::string& what) {
  EXPECT_NEAR(scaled.log_likelihood, log.log_likelihood, 1e-9 * std::abs(log.log_likelihood))
      << what;
  EXPECT_LE((scaled.gamma - log.gamma).cwiseAbs().maxCoeff(), 1e-9) << what;
  EXPECT_LE((scaled.alpha - log.alpha).cwiseAbs().maxCoeff(), 1e-9) << what;
  EXPECT_LE((scaled.xi_sum - log.xi_sum).cwiseAbs().maxCoeff(), 1e-9 * log.xi_sum.maxCoeff())
      << what;
  EXPECT_LE((scaled.log_scale - log.log_scale).cwiseAbs().maxCoeff(),
            1e-9 * log.log_scale.cwiseAbs().maxCoeff())
      << what;
}

TEST(ScaledForwardBackward, EqualsTheLogSpaceFormOnRandomModels) {
  std::mt19937_64 rng(2026);
  int scaled_runs = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int K = 2 + trial % 9;
    const bool left_right = trial % 2 == 1;
    const Eigen::Index T = trial % 3 == 0 ? 5 : (trial % 3 == 1 ? 300 : 5000);
    const Model m = random_model(K, left_right, rng);
    const Eigen::MatrixXd log_b = random_log_b(K, T, rng);
    const ForwardBackwardResult scaled = forward_backward(m.log_prior, m.log_transition, log_b);
    const ForwardBackwardResult log = forward_backward_log(m.log_prior, m.log_transition, log_b);
    const std::string what = "trial " + std::to_string(trial) + ", K = " + std::to_string(K) +
                             ", T = " + std::to_string(T);
    ASSERT_TRUE(log.log_space);
    ASSERT_TRUE(std::isfinite(log.log_likelihood)) << what;
    scaled_runs += scaled.log_space ? 0 : 1;
    expect_equal(scaled, log, what);
    if (T == 5000) {
      EXPECT_LT(log.log_likelihood, -745.0) << what << ": p would not underflow";
    }
    EXPECT_NEAR(forward_log_likelihood(m.log_prior, m.log_transition, log_b), log.log_likelihood,
                1e-9 * std::abs(log.log_likelihood))
        << what;
    if (left_right) {  // the structural zeros, exactly
      for (int i = 0; i < K; ++i)
        for (int j = 0; j < K; ++j)
          if (j != i && j != i + 1) {
            EXPECT_EQ(scaled.xi_sum(i, j), 0.0) << what;
          }
      for (int i = 1; i < K; ++i) EXPECT_EQ(scaled.gamma(i, 0), 0.0) << what;
    }
  }
  // The probability-space form did the work. It falls back where the backward pass would
  // overflow: a state the forward pass all but ruled out (α̂ below 1e-308) that the samples
  // after it favour, which these emissions (contrasts of e^70 between states) make in one of
  // the sixty (K = 10, T = 5000), and where a sample only an unreachable state explains (below).
  EXPECT_GE(scaled_runs, 57);
}

// A sample that only a state the chain cannot be in explains (state 3, left-right, at t = 1,
// by e^-2000 over the others): in probability space every reachable state's b̃ underflows to 0,
// so the sequence runs in log space, which still gives its finite likelihood.
TEST(ScaledForwardBackward, AnOutlierOnlyAnUnreachableStateExplainsFallsBackToLogSpace) {
  std::mt19937_64 rng(7);
  const Model m = random_model(3, true, rng);
  Eigen::MatrixXd log_b = random_log_b(3, 10, rng);
  log_b(2, 1) = 0.0;
  log_b(0, 1) = log_b(1, 1) = -2000.0;
  const ForwardBackwardResult r = forward_backward(m.log_prior, m.log_transition, log_b);
  EXPECT_TRUE(r.log_space);
  EXPECT_TRUE(std::isfinite(r.log_likelihood));
  expect_equal(r, forward_backward_log(m.log_prior, m.log_transition, log_b), "outlier");
}

}  // namespace
}  // namespace mimic::math
