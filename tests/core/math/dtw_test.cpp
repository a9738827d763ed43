// Dynamic Time Warping: identity, time stretching, hand-computed cases, the two-row distance.
#include "core/math/dtw.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "core/common/error.hpp"

namespace mimic {
namespace {

using Path = std::vector<std::pair<Eigen::Index, Eigen::Index>>;

Eigen::MatrixXd row(std::initializer_list<double> values) {
  Eigen::MatrixXd m(1, static_cast<Eigen::Index>(values.size()));
  Eigen::Index k = 0;
  for (double v : values) m(0, k++) = v;
  return m;
}

TEST(Dtw, IdenticalSequencesCostZeroAlongTheDiagonal) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(3, 20);
  const DtwResult r = dtw(a, a);
  EXPECT_EQ(r.cost, 0.0);
  ASSERT_EQ(r.path.size(), 20u);
  for (Eigen::Index k = 0; k < 20; ++k) {
    EXPECT_EQ(r.path[static_cast<std::size_t>(k)], std::make_pair(k, k));
  }
}

TEST(Dtw, ATimeStretchedCopyCostsZero) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(2, 6);
  Eigen::MatrixXd b(2, 12);
  for (Eigen::Index k = 0; k < 6; ++k) b.col(2 * k) = b.col(2 * k + 1) = a.col(k);
  const DtwResult r = dtw(a, b);
  EXPECT_EQ(r.cost, 0.0);
  ASSERT_EQ(r.path.size(), 12u);  // one pair per sample of b: (k, 2k), (k, 2k + 1)
  for (Eigen::Index j = 0; j < 12; ++j) {
    EXPECT_EQ(r.path[static_cast<std::size_t>(j)], std::make_pair(j / 2, j));
  }
  EXPECT_EQ(dtw(b, a).cost, 0.0);
}

TEST(Dtw, HandComputedOneDimensionalCase) {
  // a = [0, 1, 2], b = [0, 2]. Local costs |a_i - b_j|: [[0, 2], [1, 1], [2, 0]].
  // Cumulative: C00 = 0, C01 = 2, C10 = 1, C11 = 1 + min(2, 1, 0) = 1, C20 = 3,
  // C21 = 0 + min(C11 = 1, C20 = 3, C10 = 1) = 1. The tie between C10 (diagonal) and C11 is
  // broken toward the diagonal: path (0,0), (1,0), (2,1).
  const DtwResult r = dtw(row({0, 1, 2}), row({0, 2}));
  EXPECT_DOUBLE_EQ(r.cost, 1.0);
  EXPECT_EQ(r.path, (Path{{0, 0}, {1, 0}, {2, 1}}));
}

TEST(Dtw, HandComputedCaseWithAUniquePath) {
  // a = [0, 0, 1], b = [0, 1]: C = [[0, 1], [0, 1], [1, 0]] -> cost 0 through (1, 0).
  const DtwResult r = dtw(row({0, 0, 1}), row({0, 1}));
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_EQ(r.path, (Path{{0, 0}, {1, 0}, {2, 1}}));
  // Against a single sample every sample of a is paired with it: 2 + 1 + 0.
  const DtwResult one = dtw(row({1, 2, 3}), row({3}));
  EXPECT_DOUBLE_EQ(one.cost, 3.0);
  EXPECT_EQ(one.path, (Path{{0, 0}, {1, 0}, {2, 0}}));
}

TEST(Dtw, UsesTheEuclideanLocalCost) {
  Eigen::MatrixXd a(2, 1), b(2, 1);
  a << 0, 0;
  b << 3, 4;
  EXPECT_DOUBLE_EQ(dtw(a, b).cost, 5.0);
}

TEST(Dtw, RejectsMismatchedOrEmptySequences) {
  EXPECT_THROW(dtw(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(3, 3)), Error);
  EXPECT_THROW(dtw(Eigen::MatrixXd::Zero(2, 0), Eigen::MatrixXd::Zero(2, 3)), Error);
}

}  // namespace
}  // namespace mimic

// M2's two-row DTW: the same cost and path length as the full matrix's way back, exactly, also
// where ties decide the path (small integer sequences tie often).
TEST(Dtw, DistanceWithoutThePathEqualsTheFullAlignment) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> value(0, 3);
  std::uniform_int_distribution<int> length(1, 40);
  for (int trial = 0; trial < 200; ++trial) {
    const int D = 1 + trial % 3;
    Eigen::MatrixXd a(D, length(rng)), b(D, length(rng));
    for (Eigen::Index k = 0; k < a.size(); ++k) a.data()[k] = value(rng);
    for (Eigen::Index k = 0; k < b.size(); ++k) b.data()[k] = value(rng);
    const mimic::DtwResult full = mimic::dtw(a, b);
    const mimic::DtwDistance two_rows = mimic::dtw_distance(a, b);
    ASSERT_EQ(two_rows.cost, full.cost) << "trial " << trial;
    ASSERT_EQ(two_rows.path_length, static_cast<Eigen::Index>(full.path.size()))
        << "trial " << trial;
  }
  EXPECT_THROW(mimic::dtw_distance(Eigen::MatrixXd(2, 3), Eigen::MatrixXd(3, 3)), mimic::Error);
}

// Issue 13: dtw() in bounded memory gives the full matrix's path and cost exactly, through
// every level of its recursion (budgets from one row to the whole matrix), also where ties
// decide the path (integer sequences) and on real-valued random walks of different lengths.
TEST(Dtw, CheckpointedPathEqualsTheFullMatrix) {
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<int> value(0, 3);
  std::uniform_int_distribution<int> length(1, 120);
  std::normal_distribution<double> step(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int D = 1 + trial % 3;
    Eigen::MatrixXd a(D, length(rng)), b(D, length(rng));
    const bool ties = trial % 2 == 0;
    for (Eigen::MatrixXd* m : {&a, &b})
      for (Eigen::Index k = 0; k < m->cols(); ++k)
        for (int d = 0; d < D; ++d)
          (*m)(d, k) = ties ? value(rng) : (k > 0 ? (*m)(d, k - 1) : 0.0) + step(rng);
    const mimic::DtwResult full = mimic::dtw_full_matrix(a, b);
    for (const std::size_t budget :
         {std::size_t{1}, std::size_t{7}, std::size_t{64}, std::size_t{500}, std::size_t{100000}}) {
      const mimic::DtwResult bounded = mimic::dtw(a, b, budget);
      ASSERT_EQ(bounded.cost, full.cost) << "trial " << trial << ", budget " << budget;
      ASSERT_EQ(bounded.path, full.path) << "trial " << trial << ", budget " << budget;
    }
  }
  EXPECT_THROW(mimic::dtw(Eigen::MatrixXd(1, 3), Eigen::MatrixXd(1, 3), 0), mimic::Error);
}
