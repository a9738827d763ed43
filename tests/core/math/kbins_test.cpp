#include "core/math/kbins.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace mimic::math {
namespace {

TEST(KBins, SegmentsSplitTimeIntoEqualParts) {
  EXPECT_EQ(kbins_segment(10, 3, 0).first, 0);
  EXPECT_EQ(kbins_segment(10, 3, 0).last, 3);
  EXPECT_EQ(kbins_segment(10, 3, 1).last, 6);
  EXPECT_EQ(kbins_segment(10, 3, 2).last, 10);
}

TEST(KBins, StatesAreTheMomentsOfThePooledSegments) {
  // Lengths 6 and 9 with K = 3: segments of 2 and 3 samples.
  Eigen::MatrixXd a(1, 6), b(1, 9);
  a << 0, 1, 2, 3, 4, 5;
  b << 10, 11, 12, 13, 14, 15, 16, 17, 18;
  const double ridge = 1e-3;
  const auto states = kbins({a, b}, 3, ridge);
  ASSERT_EQ(states.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd pooled(5);
    pooled << a.middleCols(2 * k, 2).transpose(), b.middleCols(3 * k, 3).transpose();
    const double mean = pooled.mean();
    const double var = (pooled.array() - mean).square().mean();
    EXPECT_NEAR(states[k].mean[0], mean, 1e-12) << "state " << k;
    EXPECT_NEAR(states[k].covariance(0, 0), var + ridge, 1e-12) << "state " << k;
  }
}

TEST(KBins, AStateWithoutSamplesOrMismatchedSequencesAreErrors) {
  EXPECT_THROW(kbins({Eigen::MatrixXd::Zero(1, 2)}, 3, 0.0), Error);
  try {
    kbins({Eigen::MatrixXd::Zero(2, 5), Eigen::MatrixXd::Zero(3, 5)}, 2, 0.0);
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sequence 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mimic::math
