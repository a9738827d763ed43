// Damped least squares (Sec. V): the task is met away from singularities, the null-space term
// moves the joints without moving the task, the damping rule holds, and velocities stay bounded
// at and near a singularity.
#include "core/kinematics/damped_least_squares.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "allocation_counter.hpp"
#include "robot_test_support.hpp"

using mimic::kinematics::DampedLeastSquares;

TEST(DampedLeastSquares, MeetsTheTaskExactlyAwayFromSingularities) {
  const auto chain = mimic::test::robot("wam").chain("wam_base", "wam_tool");
  std::mt19937_64 rng(21);
  DampedLeastSquares dls(3, 7);
  Eigen::VectorXd qdot(7);
  int checked = 0;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = mimic::test::random_q(chain, rng);
    const Eigen::MatrixXd J = chain.jacobian(q).topRows(3);
    const Eigen::Vector3d xdot(0.1, -0.05, 0.2);
    ASSERT_TRUE(dls.solve(J, xdot, nullptr, qdot));
    if (dls.min_singular_value() < 0.05) continue;  // within the damped region
    ++checked;
    EXPECT_EQ(dls.damping(), 0.0);
    EXPECT_LT((J * qdot - xdot).norm(), 1e-10);
  }
  EXPECT_GT(checked, 30);
}

TEST(DampedLeastSquares, NullSpaceTermMovesTheJointsButNotTheTask) {
  const auto chain = mimic::test::robot("wam").chain("wam_base", "wam_tool");
  std::mt19937_64 rng(22);
  DampedLeastSquares dls(3, 7);
  Eigen::VectorXd with(7), without(7);
  const Eigen::VectorXd q_rest = Eigen::VectorXd::Zero(7);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q = mimic::test::random_q(chain, rng);
    const Eigen::MatrixXd J = chain.jacobian(q).topRows(3);
    if (Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues()(2) < 0.05) continue;
    const Eigen::Vector3d xdot = Eigen::Vector3d::Zero();
    Eigen::VectorXd qdot0(7);
    ASSERT_TRUE(mimic::kinematics::rest_posture_velocity(q, q_rest, 1.0, qdot0));
    ASSERT_TRUE(dls.solve(J, xdot, &qdot0, with));
    ASSERT_TRUE(dls.solve(J, xdot, nullptr, without));
    EXPECT_LT(without.norm(), 1e-12);
    EXPECT_GT(with.norm(), 1e-3 * qdot0.norm());  // the joints move ...
    EXPECT_LT((J * with).norm(), 1e-10);          // ... and the tool does not
    // Integrated for a while, the posture drifts towards rest while the tool stays put.
    const Eigen::Vector3d p0 = chain.forward(q).translation();
    const double before = (q - q_rest).norm();
    for (int s = 0; s < 200; ++s) {
      const Eigen::MatrixXd Js = chain.jacobian(q).topRows(3);
      const Eigen::Vector3d hold = 10.0 * (p0 - chain.forward(q).translation());
      Eigen::VectorXd v0(7);
      ASSERT_TRUE(mimic::kinematics::rest_posture_velocity(q, q_rest, 1.0, v0));
      ASSERT_TRUE(dls.solve(Js, hold, &v0, with));
      q += 0.01 * with;
    }
    EXPECT_LT((chain.forward(q).translation() - p0).norm(), 1e-4);
    EXPECT_LT((q - q_rest).norm(), before);
  }
}

TEST(DampedLeastSquares, DampingFollowsTheRuleAndKeepsVelocitiesBoundedAtASingularity) {
  // The WAM at q = 0 is stretched straight up: no linear velocity along z (and the base yaw,
  // the upper-arm twist and the palm yaw all turn about that one line). A position task there
  // is singular.
  const auto chain = mimic::test::robot("wam").chain("wam_base", "wam_tool");
  mimic::kinematics::DlsOptions o;
  o.max_damping = 0.05;
  o.singular_region = 0.05;
  DampedLeastSquares dls(3, 7, o);
  Eigen::VectorXd qdot(7);
  const Eigen::Vector3d up(0, 0, 1.0);  // the unreachable direction
  double worst = 0;
  for (double bend : {0.0, 1e-6, 1e-4, 1e-3, 1e-2, 3e-2}) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    q(3) = bend;  // the elbow, slightly bent
    const Eigen::MatrixXd J = chain.jacobian(q).topRows(3);
    ASSERT_TRUE(dls.solve(J, up, nullptr, qdot));
    const double s = dls.min_singular_value();
    const double expected =
        s >= o.singular_region
            ? 0.0
            : o.max_damping * std::sqrt(1 - (s / o.singular_region) * (s / o.singular_region));
    EXPECT_NEAR(dls.damping(), expected, 1e-12) << "bend " << bend;
    EXPECT_TRUE(qdot.allFinite());
    // Each singular direction's gain σ / (σ² + λ²) is at most 1 / (2 λ) for any σ.
    if (dls.damping() > 0) {
      EXPECT_LE(qdot.norm(), 1.0 / (2 * dls.damping()) + 1e-9);
    }
    worst = std::max(worst, qdot.norm());
  }
  EXPECT_LT(worst, 1e3);
  // Exactly at the singularity with no damping allowed, the plain pseudo-inverse drops the
  // unreachable direction rather than dividing by zero.
  DampedLeastSquares plain(3, 7, {0.0, 0.0});
  ASSERT_TRUE(plain.solve(chain.jacobian(Eigen::VectorXd::Zero(7)).topRows(3), up, nullptr, qdot));
  EXPECT_TRUE(qdot.allFinite());
}

TEST(DampedLeastSquares, RefusesWrongSizesAndNonFiniteInput) {
  DampedLeastSquares dls(3, 4);
  Eigen::VectorXd qdot = Eigen::VectorXd::Constant(4, 7.0);
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(3, 4);
  EXPECT_FALSE(dls.solve(Eigen::MatrixXd::Identity(3, 5), Eigen::Vector3d::Zero(), nullptr, qdot));
  J(1, 1) = std::nan("");
  EXPECT_FALSE(dls.solve(J, Eigen::Vector3d::Zero(), nullptr, qdot));
  EXPECT_EQ(qdot, Eigen::VectorXd::Constant(4, 7.0));  // untouched
  EXPECT_THROW(DampedLeastSquares(7, 4), mimic::Error);
  EXPECT_THROW(DampedLeastSquares(3, 4, {-1.0, 0.05}), mimic::Error);
}

// Liégeois's gradient: each joint pushed toward the middle of its range, harder the farther it
// is (relative to the range), an unbounded joint left alone; sizes checked.
TEST(DampedLeastSquares, JointLimitAvoidancePushesTowardTheMiddleOfEachRange) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lower(-1.0, 0.0, -inf), upper(1.0, 4.0, inf), q(0.5, 1.0, 3.0), v;
  ASSERT_TRUE(mimic::kinematics::joint_limit_avoidance_velocity(q, lower, upper, 2.0, v));
  // -g (q - c) / (n range²): joint 1: -2 (0.5) / (3 * 4), joint 2: -2 (-1) / (3 * 16).
  EXPECT_DOUBLE_EQ(v(0), -2.0 * 0.5 / 12.0);
  EXPECT_DOUBLE_EQ(v(1), 2.0 / 48.0);
  EXPECT_EQ(v(2), 0.0);
  Eigen::VectorXd wrong(2);
  EXPECT_FALSE(mimic::kinematics::joint_limit_avoidance_velocity(q, lower, upper, 2.0, wrong));
  EXPECT_FALSE(mimic::kinematics::rest_posture_velocity(q, Eigen::Vector2d::Zero(), 1.0, v));
  ASSERT_TRUE(mimic::kinematics::rest_posture_velocity(q, Eigen::Vector3d::Zero(), 2.0, v));
  EXPECT_EQ(v, -2.0 * q);
}

TEST(DampedLeastSquares, ForwardKinematicsJacobianAndSolveAllocateNothing) {
  if (!mimic::test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting is off in sanitizer builds";
  const auto chain = mimic::test::robot("icub").chain("root_link", "r_hand");
  DampedLeastSquares dls(6, 10);
  mimic::kinematics::Jacobian J(6, 10);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(10, 0.2), qdot(10), qdot0(10);
  Eigen::Matrix<double, 6, 1> xdot;
  xdot << 0.1, 0, 0, 0, 0.2, 0;
  qdot0.setConstant(0.01);
  Eigen::Isometry3d T;
  dls.solve(chain.jacobian(q), xdot, &qdot0, qdot);  // warm up
  const Eigen::VectorXd lower = chain.lower_limits(), upper = chain.upper_limits();
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(10);
  mimic::test::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    T = chain.forward(q);
    chain.jacobian(q, J);
    if (k % 2 == 0)
      mimic::kinematics::rest_posture_velocity(q, rest, 0.5, qdot0);
    else
      mimic::kinematics::joint_limit_avoidance_velocity(q, lower, upper, 0.5, qdot0);
    dls.solve(J, xdot, &qdot0, qdot);
    q += 1e-3 * qdot;
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_TRUE(T.translation().allFinite());
}
