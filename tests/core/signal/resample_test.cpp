// Linear resampling on normalised time.
#include "core/signal/resample.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace mimic {
namespace {

TEST(ResampleLinear, ReproducesALinearFunctionAtAnyLength) {
  // x(u) = (1 + 4u, -2u) sampled at 5 points of u in [0, 1].
  Eigen::MatrixXd x(2, 5);
  for (int k = 0; k < 5; ++k) {
    const double u = k / 4.0;
    x(0, k) = 1 + 4 * u;
    x(1, k) = -2 * u;
  }
  for (Eigen::Index n : {2, 3, 7, 11}) {
    const Eigen::MatrixXd y = resample_linear(x, n);
    ASSERT_EQ(y.cols(), n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double u = static_cast<double>(j) / static_cast<double>(n - 1);
      EXPECT_NEAR(y(0, j), 1 + 4 * u, 1e-12);
      EXPECT_NEAR(y(1, j), -2 * u, 1e-12);
    }
    EXPECT_EQ(y.col(n - 1), x.col(4));
  }
}

TEST(ResampleLinear, InterpolatesBetweenSamples) {
  Eigen::MatrixXd x(1, 3);
  x << 0.0, 10.0, 4.0;
  const Eigen::MatrixXd y = resample_linear(x, 5);  // u = 0, .25, .5, .75, 1
  Eigen::MatrixXd expected(1, 5);
  expected << 0.0, 5.0, 10.0, 7.0, 4.0;
  EXPECT_TRUE(y.isApprox(expected, 1e-12)) << y;
}

TEST(ResampleLinear, HandlesSingleSamplesAndRejectsBadLengths) {
  Eigen::MatrixXd one(2, 1);
  one << 3.0, 4.0;
  const Eigen::MatrixXd y = resample_linear(one, 3);
  EXPECT_EQ(y.col(0), one.col(0));
  EXPECT_EQ(y.col(2), one.col(0));
  Eigen::MatrixXd x(1, 3);
  x << 1.0, 2.0, 3.0;
  EXPECT_EQ(resample_linear(x, 1)(0, 0), 1.0);
  EXPECT_THROW(resample_linear(x, 0), Error);
  EXPECT_THROW(resample_linear(Eigen::MatrixXd(2, 0), 3), Error);
}

}  // namespace
}  // namespace mimic
