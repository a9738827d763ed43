#include "core/math/linear_systems.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <complex>

#include "core/common/error.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

constexpr int D = 2;

Gaussian random_state(std::mt19937_64& rng) {
  return Gaussian{testing::random_matrix(2 * D, 1, rng), testing::random_spd(2 * D, rng)};
}

// ẍ of Eq. (3) straight from the GMR formulas (explicit inverses, test only):
// ẋ̂(x) = μ^ẋ + Σ^ẋx (Σ^x)^-1 (x - μ^x), x̂(ẋ) = μ^x + Σ^xẋ (Σ^ẋ)^-1 (ẋ - μ^ẋ).
Eigen::VectorXd flow(const Gaussian& g, double kp, double kv, const Eigen::VectorXd& s) {
  const Eigen::VectorXd x = s.head(D), v = s.tail(D);
  const Eigen::MatrixXd S = g.covariance;
  const Eigen::VectorXd mx = g.mean.head(D), mv = g.mean.tail(D);
  const Eigen::VectorXd v_hat = mv + S.block(D, 0, D, D) * S.block(0, 0, D, D).inverse() * (x - mx);
  const Eigen::VectorXd x_hat = mx + S.block(0, D, D, D) * S.block(D, D, D, D).inverse() * (v - mv);
  Eigen::VectorXd out(2 * D);
  out << v, (v_hat - v) * kv + (x_hat - x) * kp;
  return out;
}

TEST(LinearSystems, BasicSystemHasEq2CoefficientsPolesAndEquilibrium) {
  std::mt19937_64 rng(60);
  const Gaussian g = random_state(rng);
  const BasicSystem s = basic_system(g, D);
  const Eigen::MatrixXd S = g.covariance;
  const Eigen::MatrixXd A = S.block(D, 0, D, D) * S.block(0, 0, D, D).inverse();
  EXPECT_TRUE(s.A.isApprox(A, 1e-12));
  EXPECT_TRUE(s.b.isApprox(g.mean.tail(D) - A * g.mean.head(D), 1e-12));
  ASSERT_TRUE(s.equilibrium.has_value());
  EXPECT_LT((s.A * *s.equilibrium + s.b).norm(), 1e-10);  // ẋ = 0 there
  // Poles: roots of det(A - λ I); their sum and product are trace and determinant.
  EXPECT_NEAR(s.poles.sum().real(), A.trace(), 1e-12);
  EXPECT_NEAR((s.poles[0] * s.poles[1]).real(), A.determinant(), 1e-12);
  for (int i = 0; i < D; ++i) {
    const Eigen::MatrixXcd shifted =
        A.cast<std::complex<double>>() - s.poles[i] * Eigen::MatrixXcd::Identity(D, D);
    EXPECT_LT(std::abs(shifted.determinant()), 1e-10);
  }
}

TEST(LinearSystems, UncorrelatedVelocityHasNoEquilibrium) {
  // Σ^ẋx = 0 gives A = 0: ẋ = μ^ẋ everywhere, no fixed point.
  Gaussian g{Eigen::Vector4d(0, 0, 1, 1), Eigen::Matrix4d::Identity()};
  const BasicSystem s = basic_system(g, D);
  EXPECT_LT(s.A.norm(), 1e-15);
  EXPECT_FALSE(s.equilibrium.has_value());
}

TEST(LinearSystems, ExtendedStateMatrixMatchesAFiniteDifferenceJacobianOfEq3) {
  std::mt19937_64 rng(61);
  const Gaussian g = random_state(rng);
  const double kp = 40.0, kv = 7.0, dt = 0.003;
  const ExtendedSystem s = extended_system(g, D, kp, kv, dt);
  // The flow is affine, so central differences are exact up to rounding.
  const double h = 1e-4;
  const Eigen::VectorXd s0 = testing::random_matrix(2 * D, 1, rng);
  Eigen::MatrixXd J(2 * D, 2 * D);
  for (int c = 0; c < 2 * D; ++c) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(2 * D, c) * h;
    J.col(c) = (flow(g, kp, kv, s0 + e) - flow(g, kp, kv, s0 - e)) / (2 * h);
  }
  EXPECT_TRUE(s.state_matrix.isApprox(J, 1e-7)) << s.state_matrix << "\n\n" << J;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2 * D);
  EXPECT_TRUE(s.offset.isApprox(flow(g, kp, kv, zero), 1e-10));
  EXPECT_EQ(s.poles_continuous.size(), 2 * D);  // "four poles per Gaussian" for D = 2
}

TEST(LinearSystems, DiscreteMapIsOneSemiImplicitEulerStep) {
  std::mt19937_64 rng(62);
  const Gaussian g = random_state(rng);
  const double kp = 25.0, kv = 1.0 / 0.003, dt = 0.003;
  const ExtendedSystem s = extended_system(g, D, kp, kv, dt);
  const Eigen::VectorXd s0 = testing::random_matrix(2 * D, 1, rng);
  const Eigen::VectorXd a = flow(g, kp, kv, s0).tail(D);
  Eigen::VectorXd next(2 * D);
  next.tail(D) = s0.tail(D) + dt * a;             // v ← v + ẍ Δt
  next.head(D) = s0.head(D) + dt * next.tail(D);  // x ← x + v Δt
  EXPECT_TRUE((s.discrete_matrix * s0 + s.discrete_offset).isApprox(next, 1e-12));
}

TEST(LinearSystems, WithoutStiffnessAndKvOneOverDtTheDiscreteMapIsTheBasicEulerStep) {
  std::mt19937_64 rng(63);
  const Gaussian g = random_state(rng);
  const double dt = 0.01;
  const BasicSystem basic = basic_system(g, D);
  const ExtendedSystem ext = extended_system(g, D, 0.0, 1.0 / dt, dt);
  // x ← x + Δt (A x + b), whatever the velocity was (footnote 5).
  const Eigen::VectorXd s0 = testing::random_matrix(2 * D, 1, rng);
  const Eigen::VectorXd next = ext.discrete_matrix * s0 + ext.discrete_offset;
  const Eigen::VectorXd x = s0.head(D);
  EXPECT_TRUE(next.head(D).isApprox(x + dt * (basic.A * x + basic.b), 1e-12));
  EXPECT_TRUE(next.tail(D).isApprox(basic.A * x + basic.b, 1e-12));
  // Eigenvalues: 1 + Δt eig(A), plus D zeros.
  for (int i = 0; i < D; ++i) {
    const std::complex<double> expected = 1.0 + dt * basic.poles[i];
    double closest = INFINITY;
    for (int j = 0; j < 2 * D; ++j) {
      closest = std::min(closest, std::abs(ext.poles_discrete[j] - expected));
    }
    EXPECT_LT(closest, 1e-9) << "missing 1 + dt * " << basic.poles[i];
  }
  int zeros = 0;
  for (int j = 0; j < 2 * D; ++j) zeros += std::abs(ext.poles_discrete[j]) < 1e-9;
  EXPECT_EQ(zeros, D);
}

TEST(LinearSystems, StabilityPredicates) {
  Eigen::VectorXcd poles(2);
  poles << std::complex<double>(-1, 3), std::complex<double>(-0.1, -3);
  EXPECT_TRUE(is_stable_continuous(poles));
  EXPECT_FALSE(is_stable_discrete(poles));
  poles[1] = {0.0, 0.5};
  EXPECT_FALSE(is_stable_continuous(poles));
  poles << std::complex<double>(0.5, 0.5), std::complex<double>(-0.9, 0);
  EXPECT_TRUE(is_stable_discrete(poles));
  poles[0] = {1.0, 0.0};
  EXPECT_FALSE(is_stable_discrete(poles));
}

TEST(LinearSystems, WrongSizesAndStepAreErrors) {
  const Gaussian g{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  EXPECT_THROW(basic_system(g, D), Error);
  const Gaussian ok{Eigen::Vector4d::Zero(), Eigen::Matrix4d::Identity()};
  EXPECT_THROW(extended_system(ok, D, 1.0, 1.0, 0.0), Error);
}

}  // namespace
}  // namespace mimic::math
