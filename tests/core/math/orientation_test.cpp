// The paper's three-component quaternion (Sec. V): round trip, hemisphere, and the rate
// matrix E(q) against the derivative of a rotation integrated at a known angular velocity.
#include "core/math/orientation.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace mimic::math;

namespace {

/// A random orientation with w > 0.3 (clear of the fold) turning at a random ω: q(t) =
/// exp(ω t) q, for finite differences at t = ±h.
struct Turning {
  Eigen::Quaterniond q;
  Eigen::Vector3d omega;  // base-frame axes
  Eigen::Quaterniond at(double t) const {
    return Eigen::Quaterniond(Eigen::AngleAxisd(omega.norm() * t, omega.normalized())) * q;
  }
};

Turning random_turning(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Turning r;
  r.q = Eigen::Quaterniond(std::abs(n(rng)) + 0.3, n(rng), n(rng), n(rng)).normalized();
  r.omega = Eigen::Vector3d(n(rng), n(rng), n(rng));
  return r;
}

}  // namespace

TEST(Orientation, ThreeComponentsReconstructTheRotation) {
  std::mt19937_64 rng(41);
  std::normal_distribution<double> n(0, 1);
  for (int k = 0; k < 200; ++k) {
    Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    q.normalize();
    const Eigen::Quaterniond back = quaternion_from_vector(quaternion_vector(q));
    EXPECT_GE(back.w(), 0.0);
    EXPECT_NEAR(back.angularDistance(q), 0.0, 1e-7) << k;  // the same rotation
  }
  // A vector slightly off the unit ball is a 180° rotation about it.
  const Eigen::Quaterniond half_turn = quaternion_from_vector(Eigen::Vector3d(0, 0, 1.0 + 1e-9));
  EXPECT_DOUBLE_EQ(half_turn.w(), 0.0);
  EXPECT_NEAR(half_turn.z(), 1.0, 1e-12);
}

TEST(Orientation, RateMatrixMapsTheAngularVelocityToTheVectorsRate) {
  std::mt19937_64 rng(42);
  const double h = 1e-6;
  for (int k = 0; k < 100; ++k) {
    const Turning r = random_turning(rng);
    const Eigen::Vector3d numeric =
        (quaternion_vector(r.at(h)) - quaternion_vector(r.at(-h))) / (2 * h);
    EXPECT_LT((quaternion_vector_rate(r.q) * r.omega - numeric).norm(), 1e-7) << k;
    EXPECT_NEAR(quaternion_vector_rate(r.q).determinant(), r.q.w() / 8, 1e-12);
  }
}

// Ė ω: the derivative of E(q(t)) while q turns at the constant ω.
TEST(Orientation, RateMatrixDerivativeMatchesFiniteDifferences) {
  std::mt19937_64 rng(43);
  const double h = 1e-6;
  for (int k = 0; k < 100; ++k) {
    const Turning r = random_turning(rng);
    const Eigen::Matrix3d numeric =
        (quaternion_vector_rate(r.at(h)) - quaternion_vector_rate(r.at(-h))) / (2 * h);
    EXPECT_LT((quaternion_vector_rate_dot(r.q, r.omega) - numeric).norm(), 1e-7) << k;
  }
}
