// Second-order finite differences on uniform and non-uniform grids.
#include "core/signal/differentiation.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace mimic {
namespace {

TEST(CentralDifferences, DifferentiatesAQuadraticExactlyOnANonUniformGrid) {
  Eigen::VectorXd t(7);
  t << -1.0, -0.7, -0.1, 0.0, 0.05, 0.6, 2.0;
  Eigen::MatrixXd x(2, 7);
  for (Eigen::Index k = 0; k < 7; ++k) {
    x(0, k) = 2 * t(k) * t(k) - t(k) + 4;  // derivative 4 t - 1
    x(1, k) = -0.5 * t(k) * t(k);          // derivative -t
  }
  const Eigen::MatrixXd v = central_differences(x, t);
  ASSERT_EQ(v.rows(), 2);
  ASSERT_EQ(v.cols(), 7);
  for (Eigen::Index k = 0; k < 7; ++k) {
    EXPECT_NEAR(v(0, k), 4 * t(k) - 1, 1e-12) << "sample " << k;
    EXPECT_NEAR(v(1, k), -t(k), 1e-12) << "sample " << k;
  }
}

TEST(CentralDifferences, IsTheSymmetricDifferenceInsideAUniformGrid) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(5, 0.0, 0.4);  // h = 0.1
  Eigen::MatrixXd x(1, 5);
  x << 0.0, 1.0, 0.0, 3.0, 2.0;
  const Eigen::MatrixXd v = central_differences(x, t);
  EXPECT_NEAR(v(0, 1), (0.0 - 0.0) / 0.2, 1e-12);
  EXPECT_NEAR(v(0, 2), (3.0 - 1.0) / 0.2, 1e-12);
  EXPECT_NEAR(v(0, 3), (2.0 - 0.0) / 0.2, 1e-12);
  // Ends: (-3 x0 + 4 x1 - x2) / 2h and (x_{T-3} - 4 x_{T-2} + 3 x_{T-1}) / 2h.
  EXPECT_NEAR(v(0, 0), (-0.0 + 4.0 - 0.0) / 0.2, 1e-12);
  EXPECT_NEAR(v(0, 4), (0.0 - 12.0 + 6.0) / 0.2, 1e-12);
}

TEST(CentralDifferences, HandlesShortInputs) {
  Eigen::VectorXd t2(2);
  t2 << 1.0, 1.5;
  Eigen::MatrixXd x2(1, 2);
  x2 << 2.0, 3.0;
  const Eigen::MatrixXd v2 = central_differences(x2, t2);
  EXPECT_DOUBLE_EQ(v2(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(v2(0, 1), 2.0);
  const Eigen::MatrixXd v1 =
      central_differences(Eigen::MatrixXd::Ones(3, 1), Eigen::VectorXd::Zero(1));
  EXPECT_EQ(v1, Eigen::MatrixXd::Zero(3, 1));
}

TEST(CentralDifferences, RejectsMismatchedOrNonIncreasingTimes) {
  EXPECT_THROW(central_differences(Eigen::MatrixXd::Zero(2, 4), Eigen::VectorXd::Zero(3)), Error);
  Eigen::VectorXd t(3);
  t << 0.0, 1.0, 1.0;
  EXPECT_THROW(central_differences(Eigen::MatrixXd::Zero(2, 3), t), Error);
}

}  // namespace
}  // namespace mimic
