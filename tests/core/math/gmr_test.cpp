#include "core/math/gmr.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <limits>

#include "core/common/error.hpp"
#include "core/math/forward_variable.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

// Closed-form conditional of N(μ, Σ) given the inputs, with explicit inverses (test only).
Gaussian conditional(const Gaussian& g, const std::vector<int>& in, const std::vector<int>& out,
                     const Eigen::VectorXd& x) {
  const Eigen::MatrixXd inv = g.covariance(in, in).inverse();
  const Eigen::MatrixXd s_oi = g.covariance(out, in);
  return Gaussian{g.mean(out) + s_oi * inv * (x - g.mean(in)),
                  g.covariance(out, out) - s_oi * inv * g.covariance(in, out)};
}

std::vector<Gaussian> random_mixture(int K, int d, std::mt19937_64& rng) {
  std::vector<Gaussian> out;
  for (int k = 0; k < K; ++k) {
    out.push_back({testing::random_matrix(d, 1, rng), testing::random_spd(d, rng)});
  }
  return out;
}

TEST(Gmr, OnASingleGaussianEqualsTheClosedFormConditional) {
  std::mt19937_64 rng(30);
  const auto g = random_mixture(1, 4, rng);
  const std::vector<int> in = {0, 2}, out = {3, 1};  // non-contiguous, unordered split
  const Gmr gmr(g, in, out);
  GmrWorkspace ws = gmr.make_workspace();
  const Eigen::Vector2d x(0.3, -1.2);
  const Gaussian expected = conditional(g[0], in, out, x);
  Eigen::Vector2d mean;
  Eigen::MatrixXd cov(2, 2);
  gmr.predict(x, Eigen::VectorXd::Ones(1), mean, &cov, ws);
  EXPECT_TRUE(mean.isApprox(expected.mean, 1e-12));
  EXPECT_TRUE(cov.isApprox(expected.covariance, 1e-12));
  EXPECT_TRUE(gmr.conditional_covariance(0).isApprox(expected.covariance, 1e-12));
  const Eigen::MatrixXd A = g[0].covariance(out, in) * g[0].covariance(in, in).inverse();
  EXPECT_TRUE(gmr.A(0).isApprox(A, 1e-12));
  EXPECT_TRUE(gmr.b(0).isApprox(g[0].mean(out) - A * g[0].mean(in), 1e-12));
  EXPECT_EQ(gmr.num_components(), 1);
  EXPECT_EQ(gmr.input_dim(), 2);
  EXPECT_EQ(gmr.output_dim(), 2);
}

TEST(Gmr, MixtureOfLinearSystemsEq2EqualsEq1OnThreeComponents) {
  std::mt19937_64 rng(31);
  const auto mix = random_mixture(3, 4, rng);
  const std::vector<int> in = {0, 1}, out = {2, 3};  // [x; ẋ] with D = 2
  const Gmr gmr(mix, in, out);
  GmrWorkspace ws = gmr.make_workspace();
  const Eigen::Vector2d x(0.4, 0.1);
  Eigen::Vector3d log_b, h;
  gmr.input_log_densities(x, log_b, ws);
  ASSERT_TRUE(spatial_weights(Eigen::Vector3d::Zero(), log_b, h).ok());
  // Eq. (1): Σ h_i [μ_i^o + Σ_i^oi (Σ_i^ii)^-1 (x - μ_i^i)], with explicit inverses.
  Eigen::Vector2d eq1 = Eigen::Vector2d::Zero(), eq2 = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) {
    eq1 += h[k] * conditional(mix[k], in, out, x).mean;
    eq2 += h[k] * (gmr.A(k) * x + gmr.b(k));  // Eq. (2) from the accessors
  }
  Eigen::Vector2d predicted;
  gmr.predict(x, h, predicted, nullptr, ws);
  EXPECT_TRUE(predicted.isApprox(eq1, 1e-12));
  EXPECT_TRUE(eq2.isApprox(eq1, 1e-12));
}

TEST(Gmr, CovarianceIsTheWeightedConditionalsWithTheMeanSpreadOptional) {
  std::mt19937_64 rng(32);
  const auto mix = random_mixture(3, 3, rng);
  const std::vector<int> in = {1}, out = {0, 2};
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.2);
  const Eigen::Vector3d h(0.2, 0.5, 0.3);
  Eigen::MatrixXd within = Eigen::MatrixXd::Zero(2, 2), spread = Eigen::MatrixXd::Zero(2, 2);
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k) m += h[k] * conditional(mix[k], in, out, x).mean;
  for (int k = 0; k < 3; ++k) {
    const Gaussian c = conditional(mix[k], in, out, x);
    within += h[k] * c.covariance;
    spread += h[k] * (c.mean - m) * (c.mean - m).transpose();
  }
  Eigen::Vector2d mean;
  Eigen::MatrixXd cov(2, 2);
  const Gmr plain(mix, in, out);
  GmrWorkspace ws = plain.make_workspace();
  plain.predict(x, h, mean, &cov, ws);
  EXPECT_TRUE(cov.isApprox(within, 1e-12));
  const Gmr with_spread(mix, in, out, GmrOptions{.include_mean_spread = true});
  with_spread.predict(x, h, mean, &cov, ws);
  EXPECT_TRUE(cov.isApprox(within + spread, 1e-12));
  EXPECT_TRUE(mean.isApprox(m, 1e-12));
  Eigen::MatrixXd wrong_size;
  with_spread.predict(x, h, mean, &wrong_size, ws);  // resized, still right
  EXPECT_TRUE(wrong_size.isApprox(within + spread, 1e-12));
}

TEST(Gmr, InputLogDensitiesAreTheInputMarginals) {
  std::mt19937_64 rng(33);
  const auto mix = random_mixture(2, 3, rng);
  const Gmr gmr(mix, {2, 0}, {1});
  GmrWorkspace ws = gmr.make_workspace();
  const Eigen::Vector2d x(0.7, -0.3);
  Eigen::Vector2d log_b;
  gmr.input_log_densities(x, log_b, ws);
  for (int k = 0; k < 2; ++k) {
    const GaussianDensity marginal_density(marginal(mix[k], {2, 0}));
    EXPECT_NEAR(log_b[k], marginal_density.log_density(Eigen::VectorXd(x)), 1e-12);
    EXPECT_NEAR(gmr.input_density(k).log_peak(), marginal_density.log_peak(), 1e-12);
  }
}

TEST(Gmr, SwappedSplitGivesPositionFromVelocityAsInAppendixA) {
  std::mt19937_64 rng(34);
  const auto g = random_mixture(1, 4, rng);
  const Gmr position(g, {2, 3}, {0, 1});  // x̂ = M' ẋ + v'
  const Eigen::MatrixXd s = g[0].covariance;
  const Eigen::MatrixXd M = s.block(0, 2, 2, 2) * s.block(2, 2, 2, 2).inverse();
  EXPECT_TRUE(position.A(0).isApprox(M, 1e-12));
  EXPECT_TRUE(position.b(0).isApprox(g[0].mean.head(2) - M * g[0].mean.tail(2), 1e-12));
}

TEST(Gmr, BadSplitsAreErrors) {
  std::mt19937_64 rng(35);
  const auto mix = random_mixture(2, 3, rng);
  EXPECT_THROW(Gmr(mix, {0, 1}, {1, 2}), Error);  // overlap
  EXPECT_THROW(Gmr(mix, {0, 3}, {1}), Error);     // out of range
  EXPECT_THROW(Gmr(mix, {}, {1}), Error);         // empty
  EXPECT_THROW(Gmr({}, {0}, {1}), Error);
  auto broken = mix;
  broken[1].covariance(0, 0) = -1.0;  // input marginal no longer PD
  try {
    Gmr(broken, {0}, {1});
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::numeric);
    EXPECT_NE(std::string(e.what()).find("component 1"), std::string::npos) << e.what();
  }
}

// set_system replaces one component's linear system in Eq. (2)'s mixture, for every kernel size
// (here d = 3: a fixed-size kernel, and 2-in/3-out: the dynamic one); the other components,
// the input densities and the conditional covariances stay.
TEST(Gmr, SetSystemReplacesOneComponentsLinearSystemInTheMixture) {
  std::mt19937_64 rng(36);
  for (const int din : {3, 2}) {
    const auto mix = random_mixture(3, din + 3, rng);
    std::vector<int> in(static_cast<std::size_t>(din)), out = {din, din + 1, din + 2};
    for (int d = 0; d < din; ++d) in[static_cast<std::size_t>(d)] = d;
    const Gmr reference(mix, in, out);
    Gmr gmr(mix, in, out);
    const Eigen::MatrixXd gain = testing::random_matrix(3, din, rng);
    const Eigen::VectorXd offset = testing::random_matrix(3, 1, rng);
    gmr.set_system(1, gain, offset);
    EXPECT_TRUE(gmr.A(1).isApprox(gain) && gmr.b(1).isApprox(offset));
    GmrWorkspace ws = gmr.make_workspace(), ws_ref = reference.make_workspace();
    const Eigen::VectorXd x = testing::random_matrix(din, 1, rng);
    const Eigen::Vector3d h(0.2, 0.5, 0.3);
    Eigen::Vector3d log_b, log_b_ref, predicted, expected;
    gmr.input_log_densities(x, log_b, ws);
    reference.input_log_densities(x, log_b_ref, ws_ref);
    EXPECT_TRUE(log_b.isApprox(log_b_ref, 1e-14));
    gmr.predict(x, h, predicted, nullptr, ws);
    expected = h[0] * (reference.A(0) * x + reference.b(0)) + h[1] * (gain * x + offset) +
               h[2] * (reference.A(2) * x + reference.b(2));
    EXPECT_TRUE(predicted.isApprox(expected, 1e-12)) << "d_in = " << din;
    EXPECT_TRUE(gmr.conditional_covariance(1).isApprox(reference.conditional_covariance(1)));
    // Wrong component, sizes or values are refused, and the model is left as it was.
    EXPECT_THROW(gmr.set_system(3, gain, offset), Error);
    EXPECT_THROW(gmr.set_system(-1, gain, offset), Error);
    EXPECT_THROW(gmr.set_system(0, Eigen::MatrixXd::Zero(3, din + 1), offset), Error);
    EXPECT_THROW(gmr.set_system(0, gain, offset.head(2)), Error);
    Eigen::MatrixXd nan_gain = gain;
    nan_gain(0, 0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(gmr.set_system(0, nan_gain, offset), Error);
    EXPECT_TRUE(gmr.A(0).isApprox(reference.A(0)));
  }
}

}  // namespace
}  // namespace mimic::math
