// Natural cubic spline: interpolation, linear reproduction, a hand-solved case.
#include "core/signal/cubic_spline.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace mimic {
namespace {

TEST(NaturalCubicSpline, PassesThroughItsKnots) {
  const std::vector<double> x = {0.0, 0.3, 1.0, 1.1, 4.0};
  const std::vector<double> y = {1.0, -2.0, 0.5, 3.0, 0.0};
  const NaturalCubicSpline s(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s(x[i]), y[i], 1e-12);
  EXPECT_EQ(s.second_derivatives().front(), 0.0);
  EXPECT_EQ(s.second_derivatives().back(), 0.0);
}

TEST(NaturalCubicSpline, ReproducesAStraightLine) {
  const NaturalCubicSpline s({0.0, 1.0, 2.5, 3.0}, {1.0, 3.0, 6.0, 7.0});  // y = 2x + 1
  for (double x : {0.2, 0.9, 1.7, 2.8}) EXPECT_NEAR(s(x), 2 * x + 1, 1e-12);
}

TEST(NaturalCubicSpline, MatchesAHandSolvedSymmetricCase) {
  // Knots (0,0), (h,a), (2h,0) with h = 2, a = 3: 4h M1 = -12a/h, so M1 = -3a/h^2 = -9/4.
  // At x = h/2: M1 (h/2)^3/(6h) + (0 - 0) + (a - M1 h^2/6) (1/2) = -a/16 + 3a/4 = 11a/16.
  const NaturalCubicSpline s({0.0, 2.0, 4.0}, {0.0, 3.0, 0.0});
  EXPECT_NEAR(s.second_derivatives()[1], -9.0 / 4.0, 1e-12);
  EXPECT_NEAR(s(1.0), 33.0 / 16.0, 1e-12);
  EXPECT_NEAR(s(3.0), 33.0 / 16.0, 1e-12);
}

TEST(NaturalCubicSpline, HasAContinuousSlopeAtInteriorKnots) {
  const std::vector<double> x = {0.0, 0.3, 1.0, 1.1, 4.0};
  const NaturalCubicSpline s(x, {1.0, -2.0, 0.5, 3.0, 0.0});
  const double eps = 1e-6;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double left = (s(x[i]) - s(x[i] - eps)) / eps;
    const double right = (s(x[i] + eps) - s(x[i])) / eps;
    // One-sided slopes differ by about |S''| eps, well below 1e-3 here.
    EXPECT_NEAR(left, right, 1e-3) << "knot " << i;
  }
}

TEST(NaturalCubicSpline, RejectsBadKnots) {
  EXPECT_THROW(NaturalCubicSpline({0.0}, {1.0}), Error);
  EXPECT_THROW(NaturalCubicSpline({0.0, 1.0}, {1.0}), Error);
  EXPECT_THROW(NaturalCubicSpline({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}), Error);
}

}  // namespace
}  // namespace mimic
