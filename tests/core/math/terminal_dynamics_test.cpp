// The demonstrations' end as a stable equilibrium (core/math/terminal_dynamics.hpp).
#include "core/math/terminal_dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "core/common/error.hpp"
#include "core/math/gmr.hpp"
#include "test_support.hpp"

using namespace mimic::math;

namespace {

/// The moments (as a Gaussian over [x; ẋ]) of samples of ẋ = A (x - g) + noise around a centre.
Gaussian sampled_state(const Eigen::MatrixXd& A, const Eigen::VectorXd& goal,
                       const Eigen::VectorXd& centre, double spread, double noise, int n,
                       std::mt19937_64& rng) {
  const Eigen::Index D = goal.size();
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd xi(2 * D, n);
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd x(D), e(D);
    for (Eigen::Index d = 0; d < D; ++d) x(d) = centre(d) + spread * normal(rng);
    for (Eigen::Index d = 0; d < D; ++d) e(d) = noise * normal(rng);
    xi.col(k) << x, A * (x - goal) + e;
  }
  Gaussian g;
  g.mean = xi.rowwise().mean();
  const Eigen::MatrixXd c = xi.colwise() - g.mean;
  g.covariance = c * c.transpose() / n;
  return g;
}

double max_symmetric_eigenvalue(const Eigen::MatrixXd& A) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (A + A.transpose()))
      .eigenvalues()
      .maxCoeff();
}

}  // namespace

TEST(TerminalDynamics, RecoversAStableSystemThroughTheGoalFromItsStatesMoments) {
  std::mt19937_64 rng(3);
  Eigen::Matrix2d A;
  A << -3.0, 1.0, -1.0, -2.0;  // a contracting spiral into the goal
  const Eigen::Vector2d goal(1.0, -2.0);
  const Gaussian g = sampled_state(A, goal, Eigen::Vector2d(2.0, -1.0), 0.8, 0.01, 4000, rng);
  TerminalOptions o;
  o.ridge = 0.0;
  const TerminalSystem t = terminal_system(g, goal, o);
  EXPECT_LT((t.A - A).norm(), 0.02 * A.norm()) << t.A;
  EXPECT_GT(t.contraction, 0.0);
  EXPECT_LT((t.A * t.A_inverse - Eigen::Matrix2d::Identity()).norm(), 1e-12);
}

TEST(TerminalDynamics, AnUnstableFitIsShiftedUntilItsSymmetricPartContracts) {
  std::mt19937_64 rng(4);
  Eigen::Matrix2d A;
  A << 0.5, 2.0, -2.0, 0.3;  // expanding: the goal repels
  const Eigen::Vector2d goal(0.0, 0.0);
  const Gaussian g = sampled_state(A, goal, Eigen::Vector2d(1.0, 1.0), 0.5, 0.01, 2000, rng);
  TerminalOptions o;
  o.ridge = 0.0;
  const TerminalSystem t = terminal_system(g, goal, o);
  const double rate_floor = o.rate_fraction * t.rate;
  EXPECT_LE(max_symmetric_eigenvalue(t.A), -rate_floor + 1e-9);
  EXPECT_NEAR(t.contraction, rate_floor, 1e-9);
  // The rotation (antisymmetric part) is kept.
  EXPECT_NEAR(0.5 * (t.A(0, 1) - t.A(1, 0)), 2.0, 0.05);
}

TEST(TerminalDynamics, MinContractionTiesTheApproachToATimeScale) {
  std::mt19937_64 rng(5);
  const Eigen::Matrix2d A = -0.01 * Eigen::Matrix2d::Identity();  // barely moving at the end
  const Eigen::Vector2d goal(0.0, 0.0);
  const Gaussian g = sampled_state(A, goal, Eigen::Vector2d(1.0, 0.0), 0.2, 1e-4, 1000, rng);
  TerminalOptions o;
  o.min_contraction = 2.0;
  const TerminalSystem t = terminal_system(g, goal, o);
  EXPECT_LE(max_symmetric_eigenvalue(t.A), -2.0 + 1e-9);
}

TEST(TerminalDynamics, TheRewrittenGaussiansRegressionIsTheAnchoredSystem) {
  std::mt19937_64 rng(6);
  const int D = 3;
  const Eigen::MatrixXd cov = mimic::math::testing::random_spd(2 * D, rng, 0.2);
  Gaussian state{Eigen::VectorXd::Random(2 * D), cov};
  const Eigen::VectorXd goal = Eigen::VectorXd::Random(D);
  const TerminalSystem t = terminal_system(state, goal);
  // The position marginal is untouched, so the weights h_i and L(x) do not change.
  EXPECT_EQ(t.gaussian.mean.head(D), state.mean.head(D));
  EXPECT_EQ(t.gaussian.covariance.topLeftCorner(D, D), state.covariance.topLeftCorner(D, D));
  std::vector<int> x{0, 1, 2}, v{3, 4, 5};
  const Gmr gmr({t.gaussian}, x, v);
  auto ws = gmr.make_workspace();
  Eigen::VectorXd out(D);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd q = Eigen::VectorXd::Random(D) * 3;
    gmr.predict(q, Eigen::VectorXd::Ones(1), out, nullptr, ws);
    EXPECT_LT((out - t.A * (q - goal)).norm(), 1e-9);  // Eq. (1) gives A*(x - g)
  }
  gmr.predict(goal, Eigen::VectorXd::Ones(1), out, nullptr, ws);
  EXPECT_LT(out.norm(), 1e-9);  // the goal is an equilibrium
  // Its conditional covariance is the original state's.
  const Gmr original({state}, x, v);
  EXPECT_LT((gmr.conditional_covariance(0) - original.conditional_covariance(0)).norm(), 1e-9);
}

TEST(TerminalDynamics, BadInputIsAClearError) {
  Gaussian g{Eigen::VectorXd::Zero(4), Eigen::MatrixXd::Identity(4, 4)};
  EXPECT_THROW(terminal_system(g, Eigen::VectorXd::Zero(3)), mimic::Error);
  TerminalOptions o;
  o.rate_fraction = 0.0;
  EXPECT_THROW(terminal_system(g, Eigen::VectorXd::Zero(2), o), mimic::Error);
  g.covariance(0, 0) = NAN;
  EXPECT_THROW(terminal_system(g, Eigen::VectorXd::Zero(2)), mimic::Error);
}
