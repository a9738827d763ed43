// K densities at once through the stacked kernels (core/math/stacked_densities.hpp) equal each
// density's own log_density, for every instruction set and at centres far from the origin.
#include "core/math/stacked_densities.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

TEST(StackedDensities, EqualEachDensityAtEveryPointForEveryInstructionSetAndSize) {
  std::mt19937_64 rng(150);
  for (const int d : {1, 2, 7, 9, 14, 28})
    for (const double offset : {1.0, 1000.0})
      for (const GmrIsa isa : {GmrIsa::baseline, GmrIsa::best})
        for (const bool fixed : {true, false}) {
          SCOPED_TRACE("d = " + std::to_string(d) + ", offset " + std::to_string(offset));
          std::vector<GaussianDensity> densities;
          for (int k = 0; k < 5; ++k)
            densities.emplace_back(offset * testing::random_matrix(d, 1, rng),
                                   testing::random_spd(d, rng, 0.05));
          const StackedDensities stacked(densities, fixed, isa);
          const Eigen::MatrixXd data = (offset * Eigen::MatrixXd::Ones(d, 1)).replicate(1, 300) +
                                       3.0 * offset * testing::random_matrix(d, 300, rng);
          Eigen::MatrixXd log_b;
          stacked.log_densities(data, log_b);
          ASSERT_EQ(log_b.rows(), 5);
          ASSERT_EQ(log_b.cols(), 300);
          Eigen::VectorXd ws(d);
          for (int k = 0; k < 5; ++k)
            for (Eigen::Index n = 0; n < data.cols(); ++n) {
              const double expected = densities[k].log_density(data.col(n), ws);
              ASSERT_NEAR(log_b(k, n), expected, 1e-10 * (1.0 + std::abs(expected)))
                  << "state " << k << ", point " << n;
            }
        }
}

TEST(StackedDensities, MismatchedDimensionsAreErrors) {
  std::mt19937_64 rng(151);
  std::vector<GaussianDensity> densities;
  densities.emplace_back(Eigen::VectorXd::Zero(2), testing::random_spd(2, rng));
  densities.emplace_back(Eigen::VectorXd::Zero(3), testing::random_spd(3, rng));
  EXPECT_THROW(StackedDensities{densities}, Error);
  EXPECT_THROW(StackedDensities{std::vector<GaussianDensity>{}}, Error);
  densities.pop_back();
  Eigen::MatrixXd out;
  EXPECT_THROW(StackedDensities(densities).log_densities(Eigen::MatrixXd::Zero(3, 4), out), Error);
}

}  // namespace
}  // namespace mimic::math
