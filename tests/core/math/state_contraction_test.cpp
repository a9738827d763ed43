// The per-state bound on expansion (core/math/state_contraction.hpp).
#include "core/math/state_contraction.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "core/common/error.hpp"
#include "core/math/gmr.hpp"
#include "test_support.hpp"

using namespace mimic::math;

namespace {

/// A Gaussian over [x; ẋ] whose GMR of ẋ given x is μ^ẋ + A (x - μ^x), with Σ^ẋ|x = noise² I.
Gaussian state_with_regression(const Eigen::MatrixXd& A, const Eigen::VectorXd& mean,
                               const Eigen::MatrixXd& Sxx, double noise) {
  const Eigen::Index D = A.rows();
  Gaussian g;
  g.mean = mean;
  g.covariance.resize(2 * D, 2 * D);
  g.covariance << Sxx, Sxx * A.transpose(), A * Sxx,
      A * Sxx * A.transpose() + noise * noise * Eigen::MatrixXd::Identity(D, D);
  return g;
}

Eigen::MatrixXd regression(const Gaussian& g) {
  return mimic::math::testing::state_regression_of(g);
}

Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& A) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (A + A.transpose())).eigenvalues();
}

}  // namespace

TEST(StateContraction, ExpandingDirectionsAreLoweredToTheBoundAndTheRestIsKept) {
  // Symmetric part diag(3, -5) (one expanding, one contracting direction) plus a rotation 2.
  Eigen::MatrixXd A(2, 2);
  A << 3.0, -2.0, 2.0, -5.0;
  Eigen::VectorXd mean(4);
  mean << 0.3, -0.2, 1.0, 0.5;
  Eigen::MatrixXd Sxx(2, 2);
  Sxx << 0.04, 0.01, 0.01, 0.02;
  const Gaussian g = state_with_regression(A, mean, Sxx, 0.1);

  for (const double bound : {0.0, 1.0, -0.5}) {
    SCOPED_TRACE(bound);
    const StateContraction c = bound_state_expansion(g, bound);
    EXPECT_TRUE(c.bounded);
    EXPECT_NEAR(c.largest_expansion, 3.0, 1e-9);
    const Eigen::MatrixXd B = regression(c.gaussian);
    // The symmetric part: 3 lowered to the bound; -5 (below it) as it was.
    const Eigen::VectorXd s = symmetric_eigenvalues(B);
    EXPECT_NEAR(s.maxCoeff(), bound, 1e-9);
    EXPECT_NEAR(s.minCoeff(), -5.0, 1e-9);
    // The rotation, the position marginal (weights and L(x)) and μ^ẋ are untouched.
    EXPECT_NEAR(0.5 * (B(1, 0) - B(0, 1)), 2.0, 1e-9);
    EXPECT_EQ(c.gaussian.mean, g.mean);
    EXPECT_EQ(c.gaussian.covariance.topLeftCorner(2, 2), Sxx);
    // GMR of ẋ given x is the bounded system, with the state's conditional covariance.
    const std::vector<int> x{0, 1}, v{2, 3};
    const Gmr bounded({c.gaussian}, x, v), original({g}, x, v);
    EXPECT_LT((bounded.conditional_covariance(0) - original.conditional_covariance(0)).norm(),
              1e-12);
    auto ws = bounded.make_workspace();
    Eigen::VectorXd out(2);
    const Eigen::VectorXd q = Eigen::Vector2d(0.7, 0.1);
    bounded.predict(q, Eigen::VectorXd::Ones(1), out, nullptr, ws);
    EXPECT_LT((out - (mean.tail(2) + B * (q - mean.head(2)))).norm(), 1e-12);
  }
}

TEST(StateContraction, UnderTheBoundTheDistanceToTheCentreGrowsNoFasterThanItAllows) {
  // Random states in 5-D: after the bound, d/dt ||x - μ^x||² <= 2 bound ||x - μ^x||² under the
  // state's field without its mean velocity, at any x.
  std::mt19937_64 rng(3);
  const int D = 5;
  for (int trial = 0; trial < 20; ++trial) {
    const Gaussian g{Eigen::VectorXd::Random(2 * D),
                     mimic::math::testing::random_spd(2 * D, rng, 0.3)};
    const double bound = 0.25 * trial / 20.0;
    const Eigen::MatrixXd B = regression(bound_state_expansion(g, bound).gaussian);
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Random(D);
      EXPECT_LE(2.0 * e.dot(B * e), 2.0 * bound * e.squaredNorm() + 1e-9);
    }
  }
}

TEST(StateContraction, AContractingStateIsLeftAsItIs) {
  Eigen::MatrixXd A(2, 2);
  A << -4.0, 1.0, -1.0, -2.0;
  Eigen::Vector4d mean(0, 0, 1, 1);
  const Gaussian g = state_with_regression(A, mean, Eigen::Matrix2d::Identity() * 0.01, 0.2);
  const StateContraction c = bound_state_expansion(g, 0.0);
  EXPECT_FALSE(c.bounded);
  EXPECT_NEAR(c.largest_expansion, -2.0, 1e-9);
  EXPECT_EQ(c.gaussian.covariance, g.covariance);
  // An infinite bound never changes a state.
  Eigen::MatrixXd U = -A;
  EXPECT_FALSE(bound_state_expansion(
                   state_with_regression(U, mean, Eigen::Matrix2d::Identity(), 0.1), INFINITY)
                   .bounded);
}

TEST(StateContraction, BadInputIsAClearError) {
  const Gaussian odd{Eigen::VectorXd::Zero(3), Eigen::MatrixXd::Identity(3, 3)};
  EXPECT_THROW(bound_state_expansion(odd, 0.0), mimic::Error);
  Gaussian g{Eigen::VectorXd::Zero(4), Eigen::MatrixXd::Identity(4, 4)};
  EXPECT_THROW(bound_state_expansion(g, NAN), mimic::Error);
  g.covariance(0, 0) = 0.0;  // Σ^x singular
  g.covariance(0, 2) = g.covariance(2, 0) = 0.0;
  EXPECT_THROW(bound_state_expansion(g, 0.0), mimic::Error);
  g.covariance(0, 0) = NAN;
  EXPECT_THROW(bound_state_expansion(g, 0.0), mimic::Error);
}

// bound_state_poles: the poles right of the bound are moved onto it, the others and the
// invariant subspaces kept, the position marginal and Σ^ẋ|x kept.
TEST(StatePoles, PolesRightOfTheBoundAreMovedOntoItAndTheOthersKept) {
  // A complex pair 1 ± 2i and a real pole -3, in a basis that is not orthogonal.
  Eigen::MatrixXd J(3, 3);
  J << 1.0, -2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, -3.0;
  Eigen::MatrixXd P(3, 3);
  P << 1.0, 0.4, 0.0, 0.2, 1.0, 0.3, -0.1, 0.5, 1.0;
  const Eigen::MatrixXd A = P * J * P.inverse();
  Eigen::VectorXd mean(6);
  mean << 0.1, 0.2, 0.3, 1.0, -1.0, 0.5;
  Eigen::MatrixXd Sxx(3, 3);
  Sxx << 0.05, 0.01, 0.0, 0.01, 0.03, 0.005, 0.0, 0.005, 0.02;
  const Gaussian g = state_with_regression(A, mean, Sxx, 0.2);

  const StateContraction c = bound_state_poles(g, -0.5);
  EXPECT_TRUE(c.bounded);
  EXPECT_NEAR(c.largest_expansion, 1.0, 1e-9);
  const Eigen::MatrixXd B = regression(c.gaussian);
  const Eigen::VectorXcd poles = B.eigenvalues();
  int pair = 0, real = 0;
  for (const auto& p : poles) {
    if (std::abs(p.imag()) > 1e-6) {
      ++pair;
      EXPECT_NEAR(p.real(), -0.5, 1e-9);
      EXPECT_NEAR(std::abs(p.imag()), 2.0, 1e-9);
    } else {
      ++real;
      EXPECT_NEAR(p.real(), -3.0, 1e-9);
    }
  }
  EXPECT_EQ(pair, 2);
  EXPECT_EQ(real, 1);
  // The pair's invariant plane is kept: B maps span(P e1, P e2) into itself.
  const Eigen::MatrixXd plane = P.leftCols(2);
  const Eigen::MatrixXd image = B * plane;
  const Eigen::MatrixXd in_plane = plane * plane.colPivHouseholderQr().solve(image);
  EXPECT_LT((image - in_plane).norm(), 1e-9);
  // Position marginal, μ^ẋ and Σ^ẋ|x as they were.
  EXPECT_TRUE(c.gaussian.mean.isApprox(g.mean, 1e-12));
  EXPECT_TRUE(c.gaussian.covariance.topLeftCorner(3, 3).isApprox(Sxx, 1e-12));
  const auto conditional = [](const Gaussian& s) {
    const Eigen::MatrixXd Svx = s.covariance.bottomLeftCorner(3, 3);
    return Eigen::MatrixXd(s.covariance.bottomRightCorner(3, 3) -
                           Svx * s.covariance.topLeftCorner(3, 3).llt().solve(Svx.transpose()));
  };
  EXPECT_TRUE(conditional(c.gaussian).isApprox(conditional(g), 1e-9));

  // A system already left of the bound is returned as it was; the symmetric-part bound would
  // have changed it (its symmetric part expands: a far-from-normal stable A).
  Eigen::MatrixXd stable(2, 2);
  stable << -1.0, 40.0, 0.0, -2.0;
  Eigen::VectorXd mean2(4);
  mean2 << 0.0, 0.0, 0.0, 0.0;
  const Gaussian h =
      state_with_regression(stable, mean2, 0.01 * Eigen::MatrixXd::Identity(2, 2), 0.1);
  const StateContraction kept = bound_state_poles(h, 0.0);
  EXPECT_FALSE(kept.bounded);
  EXPECT_NEAR(kept.largest_expansion, -1.0, 1e-9);
  EXPECT_EQ(kept.gaussian.covariance, h.covariance);
  EXPECT_TRUE(bound_state_expansion(h, 0.0).bounded);
  EXPECT_THROW(bound_state_poles(h, NAN), mimic::Error);
}
