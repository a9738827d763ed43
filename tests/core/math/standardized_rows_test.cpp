// standardized_rows: the scaling behind init = "kmeans_standardized".
#include <gtest/gtest.h>

#include <cmath>

#include "core/math/kmeans.hpp"

TEST(StandardizedRows, GivesEveryVaryingRowUnitDeviationAndLeavesConstantRowsAlone) {
  Eigen::MatrixXd data(3, 4);
  data << 0, 1, 2, 3,  // sd = sqrt(1.25)
      10, 30, 10, 30,  // sd = 10
      5, 5, 5, 5;      // constant
  const Eigen::MatrixXd s = mimic::math::standardized_rows(data);
  for (int r = 0; r < 2; ++r) {
    const Eigen::RowVectorXd centred = s.row(r).array() - s.row(r).mean();
    EXPECT_NEAR(std::sqrt(centred.squaredNorm() / 4.0), 1.0, 1e-12) << r;
  }
  EXPECT_EQ(s.row(2), data.row(2));
  EXPECT_NEAR(s(1, 1) - s(1, 0), 2.0, 1e-12);  // 20 / 10
}
