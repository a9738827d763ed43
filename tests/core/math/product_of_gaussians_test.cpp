#include "core/math/product_of_gaussians.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "core/common/error.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

Gaussian scalar(double mean, double variance) {
  return Gaussian{Eigen::VectorXd::Constant(1, mean), Eigen::MatrixXd::Constant(1, 1, variance)};
}

TEST(ProductOfGaussians, OfTwoScalarsMatchesTheScalarFormula) {
  const double m1 = 1.0, v1 = 0.5, m2 = 3.0, v2 = 2.0;
  const Gaussian p = product_of_gaussians({scalar(m1, v1), scalar(m2, v2)});
  EXPECT_NEAR(p.covariance(0, 0), v1 * v2 / (v1 + v2), 1e-15);
  EXPECT_NEAR(p.mean[0], (m1 * v2 + m2 * v1) / (v1 + v2), 1e-15);
}

TEST(ProductOfGaussians, OfAGaussianWithItselfHalvesTheCovarianceAndKeepsTheMean) {
  std::mt19937_64 rng(40);
  const Gaussian g{testing::random_matrix(3, 1, rng), testing::random_spd(3, rng)};
  const Gaussian p = product_of_gaussians({g, g});
  EXPECT_TRUE(p.covariance.isApprox(0.5 * g.covariance, 1e-12));
  EXPECT_TRUE(p.mean.isApprox(g.mean, 1e-12));
}

TEST(ProductOfGaussians, MatchesTheInformationFormWithExplicitInverses) {
  std::mt19937_64 rng(41);
  std::vector<Gaussian> factors;
  Eigen::MatrixXd precision = Eigen::MatrixXd::Zero(3, 3);
  Eigen::VectorXd information = Eigen::VectorXd::Zero(3);
  for (int n = 0; n < 3; ++n) {
    factors.push_back({testing::random_matrix(3, 1, rng), testing::random_spd(3, rng)});
    precision += factors.back().covariance.inverse();
    information += factors.back().covariance.inverse() * factors.back().mean;
  }
  const Gaussian p = product_of_gaussians(factors);
  EXPECT_TRUE(p.covariance.isApprox(precision.inverse(), 1e-10));
  EXPECT_TRUE(p.mean.isApprox(precision.inverse() * information, 1e-10));

  // The allocation-free accumulator gives the same and can be reused.
  GaussianProduct product(3);
  Eigen::VectorXd mean(3);
  Eigen::MatrixXd cov(3, 3);
  for (int round = 0; round < 2; ++round) {
    product.clear();
    for (const auto& f : factors) ASSERT_TRUE(product.add(f.mean, f.covariance));
    ASSERT_TRUE(product.finish(mean, cov));
    EXPECT_EQ(product.num_factors(), 3);
    EXPECT_TRUE(mean.isApprox(p.mean, 1e-14));
    EXPECT_TRUE(cov.isApprox(p.covariance, 1e-14));
  }
}

TEST(ProductOfGaussians, BadFactorsAreErrorsNamingTheFactor) {
  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;
  const Gaussian good{Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity()};
  try {
    product_of_gaussians({good, Gaussian{Eigen::Vector2d::Zero(), indefinite}});
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::numeric);
    EXPECT_NE(std::string(e.what()).find("factor 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(product_of_gaussians({good, scalar(0, 1)}), Error);
  EXPECT_THROW(product_of_gaussians({}), Error);
  GaussianProduct product(2);
  Eigen::Vector2d mean;
  Eigen::Matrix2d cov;
  EXPECT_FALSE(product.finish(mean, cov));  // nothing added
}

}  // namespace
}  // namespace mimic::math
