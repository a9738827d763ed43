// Perturbation forces (Sec. III-C): anchors, keypoints, amplitude law, determinism.
#include "core/data/perturbation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/data/test_support.hpp"

namespace mimic {
namespace {

using test::expect_error;

Eigen::VectorXd force_at(const PerturbationForce& f, std::int64_t step) {
  Eigen::VectorXd out(f.dim());
  f.at(step, out.data());
  return out;
}

TEST(PerturbationForce, IsZeroAtBothEndsAndOutsideTheMotion) {
  const PerturbationForce f(3, 500, 0.01, 2.0, 42);
  ASSERT_EQ(f.samples().rows(), 3);
  ASSERT_EQ(f.samples().cols(), 500);
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(force_at(f, 0)(d), 0.0);
    EXPECT_EQ(force_at(f, 499)(d), 0.0);
    EXPECT_EQ(force_at(f, -1)(d), 0.0);
    EXPECT_EQ(force_at(f, 500)(d), 0.0);
  }
  EXPECT_GT(f.samples().cwiseAbs().maxCoeff(), 0.0);
}

TEST(PerturbationForce, PassesThroughItsKeypoints) {
  const PerturbationForce f(2, 300, 0.003, 1.5, 7, 5);
  const auto& steps = f.keypoint_steps();
  ASSERT_EQ(steps.size(), 5u);
  for (std::size_t j = 0; j < steps.size(); ++j) {
    EXPECT_GT(steps[j], 0);
    EXPECT_LT(steps[j], 299);
    if (j > 0) {
      EXPECT_GT(steps[j], steps[j - 1]);  // sorted and distinct
    }
    for (int d = 0; d < 2; ++d) {
      EXPECT_NEAR(force_at(f, steps[j])(d),
                  f.keypoint_amplitudes()(d, static_cast<Eigen::Index>(j)), 1e-12);
      EXPECT_NEAR(f.samples()(d, steps[j]), force_at(f, steps[j])(d), 0.0);
    }
  }
}

TEST(PerturbationForce, ZeroSigmaGivesZeroForce) {
  const PerturbationForce f(4, 100, 0.01, 0.0, 3);
  EXPECT_EQ(f.samples(), Eigen::MatrixXd::Zero(4, 100));
}

TEST(PerturbationForce, KeypointAmplitudesAreUniformWithStandardDeviationSigma) {
  // a ~ U(-s sqrt(3), s sqrt(3)): E[a^2] = s^2, Var[a^2] = E[a^4] - s^4 = 9 s^4 / 5 - s^4
  // = 0.8 s^4. Over n = 2000 seeds x 4 keypoints x 2 dims = 16000 draws the mean of a^2
  // has standard error s^2 sqrt(0.8 / n) = 0.0071 s^2; the test allows 5 standard errors.
  const double sigma = 0.7;
  const double half_width = sigma * std::sqrt(3.0);
  double sum_sq = 0.0, sum = 0.0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    const PerturbationForce f(2, 200, 0.01, sigma, seed);
    const Eigen::MatrixXd& a = f.keypoint_amplitudes();
    ASSERT_LE(a.cwiseAbs().maxCoeff(), half_width);
    sum_sq += a.squaredNorm();
    sum += a.sum();
    n += static_cast<int>(a.size());
  }
  ASSERT_EQ(n, 16000);
  const double mean_sq = sum_sq / n;
  const double standard_error = sigma * sigma * std::sqrt(0.8 / n);
  EXPECT_NEAR(mean_sq, sigma * sigma, 5 * standard_error);
  // The mean: std sigma / sqrt(n) = 0.0055, 5 standard errors allowed.
  EXPECT_NEAR(sum / n, 0.0, 5 * sigma / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(std::sqrt(mean_sq), sigma, 0.025 * sigma);
}

TEST(PerturbationForce, IsDeterministicPerSeed) {
  const PerturbationForce a(2, 400, 0.01, 1.0, 11);
  const PerturbationForce b(2, 400, 0.01, 1.0, 11);
  const PerturbationForce c(2, 400, 0.01, 1.0, 12);
  EXPECT_EQ(a.samples(), b.samples());
  EXPECT_EQ(a.keypoint_steps(), b.keypoint_steps());
  EXPECT_GT((a.samples() - c.samples()).norm(), 1e-6);
}

TEST(PerturbationForce, ScalesLinearlyWithSigma) {
  // Same seed, same draws: the force is proportional to sigma.
  const PerturbationForce one(2, 250, 0.01, 1.0, 5);
  const PerturbationForce three(2, 250, 0.01, 3.0, 5);
  EXPECT_TRUE(three.samples().isApprox(3.0 * one.samples(), 1e-12));
}

TEST(PerturbationForce, RejectsBadArguments) {
  expect_error([] { PerturbationForce(0, 100, 0.01, 1.0, 1); }, {"dim = 0"});
  expect_error([] { PerturbationForce(2, 5, 0.01, 1.0, 1, 4); }, {"steps = 5", "4 keypoints"});
  expect_error([] { PerturbationForce(2, 100, 0.0, 1.0, 1); }, {"dt = 0"});
  expect_error([] { PerturbationForce(2, 100, 0.01, -1.0, 1); }, {"sigma = -1"});
  expect_error([] { PerturbationForce(2, 100, 0.01, 1.0, 1, 0); }, {"keypoints = 0"});
  EXPECT_NO_THROW(PerturbationForce(1, 6, 0.01, 1.0, 1, 4));  // every inner step a keypoint
}

}  // namespace
}  // namespace mimic
