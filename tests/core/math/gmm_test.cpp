#include "core/math/gmm.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "core/common/error.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

using testing::sample;

TEST(FitGmm, LogLikelihoodHistoryIsNonDecreasing) {
  std::mt19937_64 rng(3);
  // Overlapping random blobs in 3-D: EM has real work to do.
  Eigen::MatrixXd data(3, 600);
  for (int k = 0; k < 4; ++k) {
    const Gaussian g{2.0 * testing::random_matrix(3, 1, rng), testing::random_spd(3, rng)};
    data.middleCols(150 * k, 150) = sample(g, 150, rng);
  }
  for (const auto init : {EmOptions::Init::kmeans, EmOptions::Init::kbins}) {
    EmOptions options;
    options.num_states = 4;
    options.tolerance = 1e-10;
    options.init = init;
    const auto [gmm, report] = fit_gmm(data, options);
    ASSERT_EQ(report.history.size(), static_cast<size_t>(report.iterations) + 1);
    EXPECT_GT(report.iterations, 5);
    testing::expect_non_decreasing(report.history, 1e-9);
    EXPECT_DOUBLE_EQ(report.log_likelihood, report.history.back());
    EXPECT_NEAR(log_likelihood(gmm, data), report.log_likelihood,
                1e-9 * std::abs(report.log_likelihood));
  }
}

TEST(FitGmm, RecoversTheParametersOfAKnownMixture) {
  std::mt19937_64 rng(4);
  Eigen::Matrix2d c0, c1, c2;
  c0 << 1.0, 0.4, 0.4, 0.6;
  c1 << 0.5, -0.1, -0.1, 0.9;
  c2 << 0.8, 0.0, 0.0, 0.3;
  const std::vector<Gaussian> truth = {
      {Eigen::Vector2d(0, 0), c0}, {Eigen::Vector2d(12, 0), c1}, {Eigen::Vector2d(0, 12), c2}};
  const std::vector<int> counts = {600, 900, 1500};
  const int N = 3000;
  Eigen::MatrixXd data(2, N);
  for (int k = 0, offset = 0; k < 3; offset += counts[k], ++k) {
    data.middleCols(offset, counts[k]) = sample(truth[k], counts[k], rng);
  }
  EmOptions options;
  options.num_states = 3;
  const auto [gmm, report] = fit_gmm(data, options);
  EXPECT_TRUE(report.converged);

  std::vector<Eigen::VectorXd> true_means, est_means;
  for (const auto& g : truth) true_means.push_back(g.mean);
  for (const auto& g : gmm.components) est_means.push_back(g.mean);
  const auto perm = testing::match(true_means, est_means);
  // The means are ~12 standard deviations apart, so responsibilities are hard labels up to
  // ~exp(-70) and EM's estimates are the sample moments of each cluster. Their standard
  // errors: mean_j: sqrt(S_jj / n); covariance entry (j,l): sqrt((S_jj S_ll + S_jl^2) / n)
  // (Gaussian data); prior: sqrt(p (1 - p) / N). Five standard errors fail with
  // probability ~6e-7 per quantity.
  for (int k = 0; k < 3; ++k) {
    const auto& t = truth[k];
    const auto& e = gmm.components[perm[k]];
    const double n = counts[k];
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(e.mean[j], t.mean[j], 5 * std::sqrt(t.covariance(j, j) / n)) << k << "," << j;
      for (int l = 0; l < 2; ++l) {
        const double se = std::sqrt(
            (t.covariance(j, j) * t.covariance(l, l) + t.covariance(j, l) * t.covariance(j, l)) /
            n);
        EXPECT_NEAR(e.covariance(j, l), t.covariance(j, l), 5 * se) << k << "," << j << l;
      }
    }
    const double p = n / N;
    EXPECT_NEAR(gmm.priors[perm[k]], p, 5 * std::sqrt(p * (1 - p) / N));
  }
}

TEST(FitGmm, ResponsibilitiesAreNormalisedPosteriors) {
  std::mt19937_64 rng(5);
  const Eigen::MatrixXd data = testing::random_matrix(2, 100, rng);
  EmOptions options;
  options.num_states = 3;
  const auto [gmm, report] = fit_gmm(data, options);
  const Eigen::MatrixXd r = responsibilities(gmm, data);
  ASSERT_EQ(r.rows(), 3);
  ASSERT_EQ(r.cols(), 100);
  for (int n = 0; n < 100; ++n) {
    EXPECT_NEAR(r.col(n).sum(), 1.0, 1e-12);
    Eigen::Vector3d joint;
    for (int k = 0; k < 3; ++k) {
      joint[k] = gmm.priors[k] *
                 std::exp(GaussianDensity(gmm.components[k]).log_density(data.col(n).eval()));
    }
    EXPECT_TRUE(r.col(n).isApprox(joint / joint.sum(), 1e-10)) << "sample " << n;
  }
}

TEST(FitGmm, OnIterationSeesEveryHistoryEntryAndTheSeedMakesItDeterministic) {
  std::mt19937_64 rng(6);
  const Eigen::MatrixXd data = testing::random_matrix(2, 80, rng);
  std::vector<std::pair<int, double>> seen;
  EmOptions options;
  options.num_states = 2;
  options.on_iteration = [&](int it, double ll) { seen.emplace_back(it, ll); };
  const auto [gmm, report] = fit_gmm(data, options);
  ASSERT_EQ(seen.size(), report.history.size());
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].first, static_cast<int>(i));
    EXPECT_EQ(seen[i].second, report.history[i]);
  }
  options.on_iteration = nullptr;
  const auto again = fit_gmm(data, options);
  EXPECT_EQ(again.second.history, report.history);
}

TEST(FitGmm, DuplicatedSamplesReseedADeadComponentAndStayFinite) {
  // 100 copies each of two points and K = 3: one component collapses onto a point with only
  // the ridge as covariance, starving another one, which must be re-seeded, not turn NaN.
  Eigen::MatrixXd data(2, 200);
  data.leftCols(100).colwise() = Eigen::Vector2d(0, 0);
  data.rightCols(100).colwise() = Eigen::Vector2d(1, 1);
  EmOptions options;
  options.num_states = 3;
  options.max_iterations = 20;
  const auto [gmm, report] = fit_gmm(data, options);
  EXPECT_NEAR(gmm.priors.sum(), 1.0, 1e-12);
  EXPECT_TRUE(gmm.priors.allFinite());
  for (const auto& c : gmm.components) {
    EXPECT_TRUE(c.mean.allFinite());
    EXPECT_NO_THROW(GaussianDensity{c});
  }
  for (const double ll : report.history) EXPECT_TRUE(std::isfinite(ll));
}

TEST(FitGmm, StateRegularizationScalesEachComponentsOwnVariances) {
  // One component: its covariance is the sample covariance with the diagonal times 1 + a (the
  // correlations shrunk by 1 / (1 + a)), whatever the data's units.
  std::mt19937_64 rng(21);
  Eigen::MatrixXd data = testing::random_matrix(3, 400, rng);
  data.row(1) = 1000.0 * (data.row(1) + 0.8 * data.row(0));  // another unit, correlated
  const Eigen::VectorXd mean = data.rowwise().mean();
  const Eigen::MatrixXd centred = data.colwise() - mean;
  const Eigen::MatrixXd S = centred * centred.transpose() / 400.0;
  EmOptions options;
  options.num_states = 1;
  options.regularization = 0.0;
  options.regularization_floor = 0.0;
  options.state_regularization = 0.25;
  const auto [gmm, report] = fit_gmm(data, options);
  Eigen::MatrixXd expected = S;
  expected.diagonal() *= 1.25;
  EXPECT_LT((gmm.components[0].covariance - expected).norm(), 1e-9 * S.norm());
  options.state_regularization = -0.1;
  EXPECT_THROW(fit_gmm(data, options), Error);
}

TEST(FitGmm, BadInputsAreErrorsNamingTheProblem) {
  Eigen::MatrixXd data = Eigen::MatrixXd::Random(2, 50);
  EmOptions options;
  options.num_states = 60;
  try {
    fit_gmm(data, options);
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::argument);
    EXPECT_NE(std::string(e.what()).find("50 samples"), std::string::npos) << e.what();
  }
  options.num_states = 2;
  data(0, 7) = std::numeric_limits<double>::quiet_NaN();
  try {
    fit_gmm(data, options);
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::numeric);
    EXPECT_NE(std::string(e.what()).find("sample 7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
  data(0, 7) = 0.0;
  options.max_iterations = 0;
  EXPECT_THROW(fit_gmm(data, options), Error);
}

}  // namespace
}  // namespace mimic::math
