// exp over a vector (core/math/vector_exp.hpp): libm's values, also where Eigen's vectorised
// exp clamps its argument.
#include "core/math/vector_exp.hpp"

#include <gtest/gtest.h>

#include <iterator>
#include <limits>

namespace mimic::math {
namespace {

TEST(VectorExp, EqualsLibmAcrossTheWholeRangeAndKeepsZerosAndNaN) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Eigen::ArrayXd in = Eigen::ArrayXd::LinSpaced(4001, -800.0, 800.0);
  in(0) = -inf;
  in(1) = std::numeric_limits<double>::quiet_NaN();
  in(2) = -745.2;  // below the smallest subnormal: 0
  in(3) = -720.0;  // subnormal
  Eigen::ArrayXd out(in.size());
  exp_into(in, out);
  EXPECT_EQ(out(0), 0.0);
  EXPECT_TRUE(std::isnan(out(1)));
  EXPECT_EQ(out(2), 0.0);
  EXPECT_EQ(out(3), std::exp(-720.0));
  for (Eigen::Index i = 4; i < in.size(); ++i) {
    const double e = std::exp(in(i));
    if (std::isinf(e))
      EXPECT_EQ(out(i), e) << in(i);
    else
      EXPECT_NEAR(out(i), e, 4 * std::numeric_limits<double>::epsilon() * e) << in(i);
  }
}

// Short vectors (the forward step of a few states) take libm's exp element by element: exactly
// std::exp, at every length on both sides of the switch and at the clamp's edges.
TEST(VectorExp, ShortAndLongVectorsAgreeWithLibmAtEverySize) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double values[] = {-inf, -1000.0, -745.2, -720.0, -3.5, 0.0, 1e-300, 2.25, 709.5, 800.0};
  for (Eigen::Index n = 1; n <= 2 * kScalarExpBelow; ++n) {
    Eigen::ArrayXd in(n), out(n);
    for (Eigen::Index i = 0; i < n; ++i) in[i] = values[i % std::size(values)];
    exp_into(in, out);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double e = std::exp(in[i]);
      if (n < kScalarExpBelow || e == 0.0 || std::isinf(e))
        EXPECT_EQ(out[i], e) << "n = " << n << ", exp(" << in[i] << ")";
      else
        EXPECT_NEAR(out[i], e, 4 * std::numeric_limits<double>::epsilon() * e)
            << "n = " << n << ", exp(" << in[i] << ")";
    }
  }
}

}  // namespace
}  // namespace mimic::math
