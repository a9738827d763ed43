#include "core/math/bic.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/math/hmm.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

TEST(Bic, ParameterCountsFollowTheFormulas) {
  // K = 3, d = 2: prior 2 + transitions 6 + means 6 + covariances 3 * 3 = 23.
  EXPECT_EQ(hmm_num_parameters(3, 2), 23);
  EXPECT_EQ(gmm_num_parameters(3, 2), 17);
  // K = 1, d = 1: one mean, one variance.
  EXPECT_EQ(hmm_num_parameters(1, 1), 2);
  EXPECT_EQ(gmm_num_parameters(1, 1), 2);
  // K = 4, d = 14 (D = 7): 3 + 12 + 56 + 4 * 105.
  EXPECT_EQ(hmm_num_parameters(4, 14), 3 + 12 + 56 + 420);
  EXPECT_THROW(hmm_num_parameters(0, 2), Error);
  EXPECT_THROW(gmm_num_parameters(2, 0), Error);
}

TEST(Bic, IsMinusTwiceTheLogLikelihoodPlusThePenalty) {
  EXPECT_DOUBLE_EQ(bic(-100.0, 10, 1000), 200.0 + 10.0 * std::log(1000.0));
  EXPECT_THROW(bic(0.0, 1, 0), Error);
}

TEST(Bic, PicksTheTrueNumberOfStatesOfAKnownHmm) {
  std::mt19937_64 rng(50);
  const Hmm truth = testing::three_state_hmm();
  std::vector<Eigen::MatrixXd> sequences;
  int64_t N = 0;
  for (int m = 0; m < 10; ++m) {
    sequences.push_back(testing::sample_hmm(truth, 150, rng));
    N += sequences.back().cols();
  }
  std::vector<double> scores;
  for (int K = 1; K <= 6; ++K) {
    HmmOptions options;
    options.num_states = K;
    const auto [hmm, report] = fit_hmm(sequences, options);
    scores.push_back(bic(report.log_likelihood, hmm_num_parameters(K, 2), N));
  }
  const auto best = std::min_element(scores.begin(), scores.end()) - scores.begin();
  EXPECT_EQ(best + 1, 3) << "BIC for K = 1..6: " << ::testing::PrintToString(scores);
}

}  // namespace
}  // namespace mimic::math
