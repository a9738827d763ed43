#include "core/math/hmm.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "core/common/error.hpp"
#include "core/math/forward_backward.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

using testing::sample_hmm;
using testing::three_state_hmm;

std::vector<Eigen::MatrixXd> random_walks(std::mt19937_64& rng, int count) {
  std::vector<Eigen::MatrixXd> out;
  for (int m = 0; m < count; ++m) {
    Eigen::MatrixXd s = testing::random_matrix(2, 60 + 17 * m, rng);
    for (Eigen::Index t = 1; t < s.cols(); ++t) s.col(t) += 0.9 * s.col(t - 1);
    out.push_back(s);
  }
  return out;
}

TEST(FitHmm, BaumWelchLogLikelihoodHistoryIsNonDecreasing) {
  std::mt19937_64 rng(12);
  const auto sequences = random_walks(rng, 4);
  for (const auto topology : {Topology::ergodic, Topology::left_right}) {
    HmmOptions options;
    options.num_states = 3;
    options.tolerance = 1e-10;
    options.topology = topology;
    const auto [hmm, report] = fit_hmm(sequences, options);
    EXPECT_GT(report.iterations, 5);
    testing::expect_non_decreasing(report.history, 1e-9);
    EXPECT_NEAR(hmm_log_likelihood(hmm, sequences), report.log_likelihood,
                1e-9 * std::abs(report.log_likelihood));
    EXPECT_NO_THROW(validate(hmm));
  }
}

TEST(FitHmm, StateRegularizationScalesEachStatesOwnVariances) {
  // One state over two sequences: Baum-Welch's covariance is the pooled sample covariance with
  // the diagonal times 1 + a, so it no longer depends on the ridge relative to all the data.
  std::mt19937_64 rng(5);
  const auto sequences = random_walks(rng, 2);
  Eigen::MatrixXd pooled(2, sequences[0].cols() + sequences[1].cols());
  pooled << sequences[0], sequences[1];
  const Eigen::MatrixXd centred = pooled.colwise() - pooled.rowwise().mean();
  Eigen::MatrixXd expected = centred * centred.transpose() / static_cast<double>(pooled.cols());
  expected.diagonal() *= 1.5;
  HmmOptions options;
  options.num_states = 1;
  options.regularization = 0.0;
  options.regularization_floor = 0.0;
  options.state_regularization = 0.5;
  const auto [hmm, report] = fit_hmm(sequences, options);
  EXPECT_LT((hmm.states[0].covariance - expected).norm(), 1e-9 * expected.norm());
}

TEST(FitHmm, RecoversTheParametersOfAKnownHmm) {
  std::mt19937_64 rng(13);
  const Hmm truth = three_state_hmm();
  const int M = 40;
  std::vector<Eigen::MatrixXd> sequences;
  std::vector<std::vector<int>> paths(M);
  for (int m = 0; m < M; ++m) sequences.push_back(sample_hmm(truth, 150, rng, &paths[m]));
  // Visits n_i and transitions out of state i, from the true state paths.
  Eigen::Vector3d visits = Eigen::Vector3d::Zero(), departures = Eigen::Vector3d::Zero();
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (const auto& path : paths) {
    first[path[0]] += 1;
    for (size_t t = 0; t < path.size(); ++t) {
      visits[path[t]] += 1;
      if (t + 1 < path.size()) departures[path[t]] += 1;
    }
  }
  HmmOptions options;
  options.num_states = 3;
  const auto [hmm, report] = fit_hmm(sequences, options);
  EXPECT_TRUE(report.converged);

  std::vector<Eigen::VectorXd> true_means, est_means;
  for (const auto& g : truth.states) true_means.push_back(g.mean);
  for (const auto& g : hmm.states) est_means.push_back(g.mean);
  const auto p = testing::match(true_means, est_means);
  // States are ~10 standard deviations apart, so the posteriors are hard to ~exp(-50) and
  // Baum-Welch's estimates are the empirical statistics of the true paths. Standard errors:
  // a_ij: sqrt(a (1 - a) / departures_i) (binomial count of i -> j among departures of i);
  // Π_i: sqrt(Π (1 - Π) / M); means and covariances as for i.i.d. Gaussian samples given the
  // visits n_i. Five standard errors: ~6e-7 false-failure probability per quantity.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double a = truth.transition(i, j);
      EXPECT_NEAR(hmm.transition(p[i], p[j]), a, 5 * std::sqrt(a * (1 - a) / departures[i]))
          << i << " -> " << j;
    }
    const double pi = truth.prior[i];
    EXPECT_NEAR(hmm.prior[p[i]], pi, 5 * std::sqrt(pi * (1 - pi) / M)) << "prior " << i;
    const auto& t = truth.states[i];
    const auto& e = hmm.states[p[i]];
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(e.mean[j], t.mean[j], 5 * std::sqrt(t.covariance(j, j) / visits[i]));
      for (int l = 0; l < 2; ++l) {
        const double se = std::sqrt(
            (t.covariance(j, j) * t.covariance(l, l) + t.covariance(j, l) * t.covariance(j, l)) /
            visits[i]);
        EXPECT_NEAR(e.covariance(j, l), t.covariance(j, l), 5 * se) << i << ": " << j << l;
      }
    }
  }
}

TEST(FitHmm, LeftRightTopologyKeepsItsStructuralZeros) {
  std::mt19937_64 rng(14);
  // Three sequences sweeping through three regions in order, of different lengths.
  std::vector<Eigen::MatrixXd> sequences;
  for (const int T : {60, 75, 90}) {
    Eigen::MatrixXd s(2, T);
    for (int t = 0; t < T; ++t) {
      const int region = 3 * t / T;
      s.col(t) = Eigen::Vector2d(5.0 * region, 0.0) + 0.3 * testing::random_matrix(2, 1, rng);
    }
    sequences.push_back(s);
  }
  for (const auto init : {EmOptions::Init::kmeans, EmOptions::Init::kbins}) {
    HmmOptions options;
    options.num_states = 3;
    options.topology = Topology::left_right;
    options.init = init;
    const auto [hmm, report] = fit_hmm(sequences, options);
    EXPECT_EQ(hmm.prior, Eigen::Vector3d(1, 0, 0));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (j < i || j > i + 1) {
          EXPECT_EQ(hmm.transition(i, j), 0.0) << i << " -> " << j;
        }
      }
    }
    EXPECT_EQ(hmm.transition(2, 2), 1.0);
    // State k sits on region k: time order survived the initialisation.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(hmm.states[k].mean[0], 5.0 * k, 0.5) << k;
  }
}

TEST(ForwardBackward, MatchesBruteForceEnumerationOfAllPaths) {
  std::mt19937_64 rng(15);
  const int K = 3, T = 4;
  Eigen::VectorXd prior(3);
  prior << 0.6, 0.4, 0.0;  // a structural zero
  Eigen::MatrixXd a(3, 3);
  a << 0.7, 0.2, 0.1, 0.0, 0.5, 0.5, 0.3, 0.3, 0.4;
  const Eigen::MatrixXd log_b = -testing::random_matrix(K, T, rng).cwiseAbs();
  double total = 0.0;
  Eigen::MatrixXd gamma = Eigen::MatrixXd::Zero(K, T);
  Eigen::MatrixXd xi = Eigen::MatrixXd::Zero(K, K);
  testing::for_each_path(K, T, [&](const std::vector<int>& path) {
    const double p = testing::path_probability(prior, a, log_b, path, T);
    total += p;
    for (int t = 0; t < T; ++t) gamma(path[t], t) += p;
    for (int t = 0; t + 1 < T; ++t) xi(path[t], path[t + 1]) += p;
  });
  const auto fb = forward_backward(prior.array().log(), a.array().log(), log_b);
  EXPECT_NEAR(fb.log_likelihood, std::log(total), 1e-12);
  EXPECT_TRUE(fb.gamma.isApprox(gamma / total, 1e-12));
  EXPECT_TRUE(fb.xi_sum.isApprox(xi / total, 1e-12));
  EXPECT_EQ(fb.gamma(2, 0), 0.0);   // Π_3 = 0 stays exactly 0
  EXPECT_EQ(fb.xi_sum(1, 0), 0.0);  // a_21 = 0 stays exactly 0
}

TEST(FitHmm, BadSequencesAreErrorsNamingTheSequence) {
  HmmOptions options;
  options.num_states = 2;
  try {
    fit_hmm({Eigen::MatrixXd::Random(2, 10), Eigen::MatrixXd::Random(2, 1)}, options);
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sequence 1 has 1 samples"), std::string::npos)
        << e.what();
  }
  Eigen::MatrixXd bad = Eigen::MatrixXd::Random(2, 10);
  bad(1, 3) = std::numeric_limits<double>::quiet_NaN();
  try {
    fit_hmm({Eigen::MatrixXd::Random(2, 10), bad}, options);
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::numeric);
    EXPECT_NE(std::string(e.what()).find("sequence 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
  options.num_states = 7;
  try {
    fit_hmm({Eigen::MatrixXd::Random(2, 3), Eigen::MatrixXd::Random(2, 3)}, options);
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("6 samples"), std::string::npos) << e.what();
  }
  options.num_states = 2;
  EXPECT_THROW(fit_hmm({Eigen::MatrixXd::Random(2, 5), Eigen::MatrixXd::Random(3, 5)}, options),
               Error);
  EXPECT_THROW(fit_hmm({}, options), Error);
}

TEST(Hmm, LeftRightInitialTransitionsFollowTheMeanDuration) {
  const Eigen::MatrixXd a = left_right_transition(4, 40.0);  // K / T = 0.1
  EXPECT_DOUBLE_EQ(a(0, 0), 0.9);
  EXPECT_DOUBLE_EQ(a(0, 1), 0.1);
  EXPECT_DOUBLE_EQ(a(2, 3), 0.1);
  EXPECT_DOUBLE_EQ(a(3, 3), 1.0);
  EXPECT_EQ(a(1, 0), 0.0);
  EXPECT_EQ(a(0, 2), 0.0);
  EXPECT_DOUBLE_EQ(left_right_transition(4, 5.0)(0, 0), 0.5);  // capped at 1/2
}

}  // namespace
}  // namespace mimic::math
