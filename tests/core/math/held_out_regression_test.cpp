// Each state's regression with its ridge chosen on held-out demonstrations
// (core/math/held_out_regression.hpp).
#include "core/math/held_out_regression.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <random>

#include "core/common/error.hpp"
#include "test_support.hpp"

using namespace mimic::math;
using mimic::math::testing::state_regression_of;

namespace {

/// One sequence [x; ẋ] of ẋ = A (x - X) + quirk, integrated from x0 for n steps of dt, where
/// `quirk` is a constant velocity of this demonstration alone.
Eigen::MatrixXd linear_sequence(const Eigen::MatrixXd& A, const Eigen::VectorXd& X,
                                const Eigen::VectorXd& x0, const Eigen::VectorXd& quirk, int n,
                                double dt) {
  const Eigen::Index D = A.rows();
  Eigen::MatrixXd z(2 * D, n);
  Eigen::VectorXd x = x0;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd v = A * (x - X) + quirk;
    z.col(k) << x, v;
    x += dt * v;
  }
  return z;
}

/// The Gaussian EM would give one state over all samples (γ = 1), with `ridge` on every
/// diagonal entry of its covariance.
Gaussian pooled_state(const std::vector<Eigen::MatrixXd>& sequences, double ridge) {
  Eigen::Index N = 0;
  for (const auto& s : sequences) N += s.cols();
  Eigen::MatrixXd all(sequences.front().rows(), N);
  Eigen::Index c = 0;
  for (const auto& s : sequences) {
    all.middleCols(c, s.cols()) = s;
    c += s.cols();
  }
  Gaussian g;
  g.mean = all.rowwise().mean();
  const Eigen::MatrixXd centred = all.colwise() - g.mean;
  g.covariance = centred * centred.transpose() / static_cast<double>(N);
  g.covariance.diagonal().array() += ridge;
  return g;
}

std::vector<Eigen::MatrixXd> ones_like(const std::vector<Eigen::MatrixXd>& sequences) {
  std::vector<Eigen::MatrixXd> g;
  for (const auto& s : sequences) g.push_back(Eigen::MatrixXd::Ones(1, s.cols()));
  return g;
}

Eigen::MatrixXd spiral_system() {
  Eigen::MatrixXd A(2, 2);
  A << -3.0, -8.0, 8.0, -3.0;  // poles -3 ± 8i
  return A;
}

}  // namespace

// Demonstrations of one noise-free linear system: every held-out error is as small as the
// in-sample one, the smallest ridge wins, and A is the system's own, where the ridge EM applied
// had flattened it.
TEST(HeldOutRegression, IdenticalDynamicsKeepTheirOwnSystemWhereTheEmRidgeFlattenedIt) {
  const Eigen::MatrixXd A = spiral_system();
  const Eigen::VectorXd X = Eigen::Vector2d(0.5, 0.5);
  std::vector<Eigen::MatrixXd> sequences;
  for (const auto& x0 :
       {Eigen::Vector2d(0.8, 0.5), Eigen::Vector2d(0.5, 0.9), Eigen::Vector2d(0.2, 0.3)})
    sequences.push_back(linear_sequence(A, X, x0, Eigen::Vector2d::Zero(), 60, 0.01));
  const Gaussian em = pooled_state(sequences, 0.05);  // a ridge far above the positions' spread
  EXPECT_GT((state_regression_of(em) - A).norm(), 0.5 * A.norm());

  const auto out = held_out_regressions({em}, sequences, ones_like(sequences));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].refitted);
  EXPECT_LE(out[0].ridge, 1e-6);
  EXPECT_LT((state_regression_of(out[0].state) - A).norm(), 1e-3 * A.norm());
  // The position marginal is EM's.
  EXPECT_EQ(out[0].state.covariance.topLeftCorner(2, 2), em.covariance.topLeftCorner(2, 2));
  EXPECT_EQ(out[0].state.mean, em.mean);
  // Over EM's wider position marginal the exact A spreads the velocities more than the samples
  // do (Σ^ẋ ← A Σ^x Aᵀ + Σ^ẋ|x): a bound of 1 standard deviation refuses every such refit.
  HeldOutRegressionOptions tight;
  tight.max_velocity_spread = 1.0;
  EXPECT_FALSE(held_out_regressions({em}, sequences, ones_like(sequences), tight)[0].refitted);
}

// Demonstrations that each carry their own drift across the path: a regression that fits one
// of them mispredicts the others, so the held-out error is least at EM's own ridge and the
// state keeps (nearly) its regression.
TEST(HeldOutRegression, DemonstrationsThatDifferKeepTheRidgeOfEm) {
  const Eigen::MatrixXd A = spiral_system();
  const Eigen::VectorXd X = Eigen::Vector2d(0.5, 0.5);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  std::vector<Eigen::MatrixXd> sequences;
  for (int m = 0; m < 4; ++m) {
    const Eigen::Vector2d quirk(3.0 * n01(rng), 3.0 * n01(rng));
    Eigen::MatrixXd z = linear_sequence(A, X, Eigen::Vector2d(0.8, 0.5), quirk, 60, 0.01);
    for (Eigen::Index k = 0; k < z.cols(); ++k)
      z.bottomRows(2).col(k) += Eigen::Vector2d(2.0 * n01(rng), 2.0 * n01(rng));
    sequences.push_back(z);
  }
  const Gaussian em = pooled_state(sequences, 1e-3);
  const auto out = held_out_regressions({em}, sequences, ones_like(sequences));
  ASSERT_TRUE(out[0].refitted);
  EXPECT_GE(out[0].ridge, 0.1);
  EXPECT_LT((state_regression_of(out[0].state) - state_regression_of(em)).norm(),
            0.2 * state_regression_of(em).norm());
}

// A state that only one demonstration visits has nothing to be held out against; one whose
// only well-predicting systems expand about the centre, or are faster than the samples
// resolve, is left as EM fitted it.
TEST(HeldOutRegression, StatesWithoutEvidenceOrWithoutAnAcceptableSystemAreKept) {
  Eigen::MatrixXd expanding(2, 2);
  expanding << 2.0, -1.0, 1.0, 1.5;  // poles 1.75 ± 0.97i
  const Eigen::VectorXd X = Eigen::Vector2d(0.5, 0.5);
  std::vector<Eigen::MatrixXd> sequences;
  for (const auto& x0 : {Eigen::Vector2d(0.51, 0.5), Eigen::Vector2d(0.5, 0.52)})
    sequences.push_back(linear_sequence(expanding, X, x0, Eigen::Vector2d::Zero(), 50, 0.01));
  const Gaussian em = pooled_state(sequences, 1e-3);

  // Two states: the first holds every sample of both demonstrations, the second only a few
  // samples of the first demonstration (below min_mass in the second).
  std::vector<Eigen::MatrixXd> gammas;
  for (std::size_t m = 0; m < sequences.size(); ++m) {
    Eigen::MatrixXd gamma(2, sequences[m].cols());
    gamma.row(0).setConstant(1.0);
    gamma.row(1).setConstant(m == 0 ? 0.5 : 0.001);
    gammas.push_back(gamma);
  }
  HeldOutRegressionOptions o;
  const auto free_fit = held_out_regressions({em, em}, sequences, gammas, o);
  EXPECT_TRUE(free_fit[0].refitted);
  EXPECT_FALSE(free_fit[1].refitted);  // one demonstration only
  EXPECT_TRUE(std::isnan(free_fit[1].ridge));
  EXPECT_EQ(free_fit[1].state.covariance, em.covariance);

  o.max_real_part = 0.0;  // every candidate expands: none is taken
  const auto bounded = held_out_regressions({em, em}, sequences, gammas, o);
  EXPECT_FALSE(bounded[0].refitted);
  EXPECT_EQ(bounded[0].state.covariance, em.covariance);

  o.max_real_part = INFINITY;
  o.max_rate = 0.5;  // slower than the system's poles (|λ| = 2)
  EXPECT_FALSE(
      held_out_regressions({em}, sequences, {gammas[0].topRows(1), gammas[1].topRows(1)}, o)[0]
          .refitted);
}

TEST(HeldOutRegression, BadSizesAndOptionsAreRefused) {
  const Eigen::MatrixXd A = spiral_system();
  std::vector<Eigen::MatrixXd> sequences = {
      linear_sequence(A, Eigen::Vector2d::Zero(), Eigen::Vector2d(1, 0), Eigen::Vector2d::Zero(),
                      20, 0.01),
      linear_sequence(A, Eigen::Vector2d::Zero(), Eigen::Vector2d(0, 1), Eigen::Vector2d::Zero(),
                      20, 0.01)};
  const Gaussian g = pooled_state(sequences, 1e-3);
  const auto gammas = ones_like(sequences);
  EXPECT_THROW(held_out_regressions({g}, sequences, {gammas[0]}), mimic::Error);
  EXPECT_THROW(held_out_regressions({g, g}, sequences, gammas), mimic::Error);  // γ of 1 state
  HeldOutRegressionOptions o;
  o.ridges = {};
  EXPECT_THROW(held_out_regressions({g}, sequences, gammas, o), mimic::Error);
  o.ridges = {1.0, -1.0};
  EXPECT_THROW(held_out_regressions({g}, sequences, gammas, o), mimic::Error);
  o = {};
  o.tolerance = NAN;
  EXPECT_THROW(held_out_regressions({g}, sequences, gammas, o), mimic::Error);
  EXPECT_TRUE(held_out_regressions({}, {}, {}).empty());
}
