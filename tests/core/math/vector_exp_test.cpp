// exp over a vector (core/math/vector_exp.hpp): libm's values, also where Eigen's vectorised
// exp clamps its argument.
#include "core/math/vector_exp.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mimic::math
