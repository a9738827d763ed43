#include "core/math/forward_variable.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "core/math/gmr.hpp"
#include "core/math/hmm.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ForwardVariable, MatchesBruteForceEnumerationOverAllStatePaths) {
  std::mt19937_64 rng(20);
  const int K = 3, T = 4;
  Hmm hmm;
  hmm.prior = Eigen::Vector3d(0.5, 0.3, 0.2);
  hmm.transition.resize(3, 3);
  hmm.transition << 0.6, 0.3, 0.1, 0.2, 0.7, 0.1, 0.25, 0.25, 0.5;
  for (int k = 0; k < K; ++k)
    hmm.states.push_back({Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity()});
  const Eigen::MatrixXd log_b = -2.0 * testing::random_matrix(K, T, rng).cwiseAbs();

  // h_t(i) ∝ Σ over paths s_1..s_t ending in i of Π_{s_1} b_{s_1}(1) Π a b.
  const Eigen::MatrixXd h = forward_variable(hmm, log_b);
  ForwardFilter filter(hmm.prior, hmm.transition);
  for (int t = 1; t <= T; ++t) {
    Eigen::Vector3d alpha = Eigen::Vector3d::Zero();
    testing::for_each_path(K, t, [&](const std::vector<int>& path) {
      alpha[path[t - 1]] += testing::path_probability(hmm.prior, hmm.transition, log_b, path, t);
    });
    const auto update = filter.update(log_b.col(t - 1));
    EXPECT_EQ(update.status, ForwardStatus::ok);
    EXPECT_FALSE(update.used_fallback);
    EXPECT_TRUE(filter.h().isApprox(alpha / alpha.sum(), 1e-12)) << "t = " << t;
    EXPECT_TRUE(h.col(t - 1).isApprox(alpha / alpha.sum(), 1e-12)) << "t = " << t;
    // Σ of the normalisers is log p(x_1..x_t).
    EXPECT_NEAR(filter.log_likelihood(), std::log(alpha.sum()), 1e-12) << "t = " << t;
  }
}

TEST(ForwardVariable, FarFromEveryStateStaysFiniteNormalisedAndReportsTheFallback) {
  std::vector<Gaussian> states;
  for (int k = 0; k < 3; ++k) {
    states.push_back({Eigen::Vector2d(k, 0), 0.01 * Eigen::Matrix2d::Identity()});
  }
  const Gmr gmr(states, {0}, {1});
  GmrWorkspace ws = gmr.make_workspace();
  Eigen::Vector3d log_b;
  ForwardFilter filter(Eigen::Vector3d(1, 0, 0), Eigen::Matrix3d::Constant(1.0 / 3));
  gmr.input_log_densities(Eigen::VectorXd::Constant(1, 0.1), log_b, ws);
  ASSERT_TRUE(filter.update(log_b).status == ForwardStatus::ok);

  // Far away but representable: log-space arithmetic still gives an ordinary answer.
  gmr.input_log_densities(Eigen::VectorXd::Constant(1, 1e6), log_b, ws);
  const auto far = filter.update(log_b);
  EXPECT_EQ(far.status, ForwardStatus::ok);
  EXPECT_TRUE(filter.h().allFinite());
  EXPECT_NEAR(filter.h().sum(), 1.0, 1e-12);
  EXPECT_GT(filter.h()[2], 0.999);  // state 3 is the closest

  // So far that every density is exactly 0 (log b = -inf): reported, h stays usable.
  const Eigen::Vector3d before = filter.h();
  gmr.input_log_densities(Eigen::VectorXd::Constant(1, 1e300), log_b, ws);
  ASSERT_TRUE((log_b.array() == -kInf).all());
  const auto lost = filter.update(log_b);
  EXPECT_EQ(lost.status, ForwardStatus::underflow);
  EXPECT_EQ(lost.log_normalizer, -kInf);
  EXPECT_EQ(filter.h(), before);

  // Step-level function: underflow reported, h left unchanged, no NaN.
  Eigen::Vector3d h(0.2, 0.3, 0.5);
  Eigen::VectorXd work(9);
  const auto step = forward_step(h, Eigen::Matrix3d::Identity(), log_b, work);
  EXPECT_EQ(step.status, ForwardStatus::underflow);
  EXPECT_EQ(h, Eigen::Vector3d(0.2, 0.3, 0.5));
}

TEST(ForwardVariable, MassOnlyOnImpossibleStatesFallsBackToSpatialWeights) {
  // Absorbing state 3 holds all the mass, but x cannot come from it: the HMM step underflows
  // and the filter uses h ∝ N(x) over the other states instead.
  Eigen::Matrix3d a;
  a << 0.5, 0.5, 0.0, 0.0, 0.5, 0.5, 0.0, 0.0, 1.0;
  ForwardFilter filter(Eigen::Vector3d(0, 0, 1), a);
  ASSERT_TRUE(filter.update(Eigen::Vector3d(-1, -1, -1)).status == ForwardStatus::ok);
  EXPECT_EQ(filter.h(), Eigen::Vector3d(0, 0, 1));
  const auto u = filter.update(Eigen::Vector3d(-1.0, -2.0, -kInf));
  EXPECT_EQ(u.status, ForwardStatus::underflow);
  EXPECT_TRUE(u.used_fallback);
  const double e = std::exp(-1.0);
  EXPECT_TRUE(filter.h().isApprox(Eigen::Vector3d(1.0, e, 0.0) / (1.0 + e), 1e-12));
  EXPECT_NEAR(u.log_normalizer, std::log(std::exp(-1.0) + std::exp(-2.0)) - std::log(3.0), 1e-12);

  // A transition row of zeros predicts no mass at all.
  Eigen::Vector3d h(1, 0, 0);
  Eigen::VectorXd work(9);
  const auto step = forward_step(h, Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero(), work);
  EXPECT_EQ(step.status, ForwardStatus::no_predicted_mass);
  EXPECT_EQ(h, Eigen::Vector3d(1, 0, 0));
  // NaN observations are invalid input, never propagated.
  const auto nan =
      forward_step(h, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, std::nan(""), 0), work);
  EXPECT_EQ(nan.status, ForwardStatus::invalid_input);
  EXPECT_EQ(h, Eigen::Vector3d(1, 0, 0));
}

TEST(ForwardVariable, ProbabilitySpaceUnderflowIsRecoveredInLogSpace) {
  // Predicted mass (1e-320, 1), log b = (0, -800): both products underflow in double, the
  // exact answer is h_2 / h_1 = exp(-800) / 1e-320.
  const double tiny = 1e-320;
  Eigen::Vector2d h(tiny, 1.0);
  Eigen::VectorXd work(6);
  const auto step = forward_step(h, Eigen::Matrix2d::Identity(), Eigen::Vector2d(0, -800), work);
  ASSERT_EQ(step.status, ForwardStatus::ok);
  EXPECT_NEAR(std::log(h[1]) - std::log(h[0]), -800.0 - std::log(tiny), 1e-9);
  EXPECT_NEAR(h.sum(), 1.0, 1e-15);
  // log(tiny + exp(-800)) = log(tiny) + log1p(exp(-800) / tiny)
  EXPECT_NEAR(step.log_normalizer, std::log(tiny) + std::log1p(std::exp(-800.0 - std::log(tiny))),
              1e-9);
}

TEST(SpatialWeights, AreNormalisedPriorTimesDensityWithAPriorFallback) {
  const Eigen::Vector3d log_priors = Eigen::Vector3d(0.2, 0.3, 0.5).array().log();
  const Eigen::Vector3d log_b(-1.0, -3.0, -0.5);
  Eigen::Vector3d h;
  const auto ok = spatial_weights(log_priors, log_b, h);
  ASSERT_TRUE(ok.ok());
  const Eigen::Vector3d joint = (log_priors + log_b).array().exp();
  EXPECT_TRUE(h.isApprox(joint / joint.sum(), 1e-14));
  EXPECT_NEAR(ok.log_normalizer, std::log(joint.sum()), 1e-14);

  const auto lost = spatial_weights(log_priors, Eigen::Vector3d::Constant(-kInf), h);
  EXPECT_EQ(lost.status, ForwardStatus::underflow);
  EXPECT_TRUE(h.isApprox(Eigen::Vector3d(0.2, 0.3, 0.5), 1e-14));
  const auto nan = spatial_weights(log_priors, Eigen::Vector3d(0, std::nan(""), 0), h);
  EXPECT_EQ(nan.status, ForwardStatus::invalid_input);
  EXPECT_TRUE(h.allFinite());
  EXPECT_NEAR(h.sum(), 1.0, 1e-14);
}

}  // namespace
}  // namespace mimic::math
