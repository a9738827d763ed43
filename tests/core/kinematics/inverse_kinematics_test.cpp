// Position IK by damped least squares (position_ik.hpp) and its Ceres refinement
// (ik_refinement.hpp) on the shipped robots: random reachable targets (the forward kinematics
// of random postures within the limits), reached from another posture.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/kinematics/ik_refinement.hpp"
#include "core/kinematics/position_ik.hpp"
#include "robot_test_support.hpp"

using mimic::kinematics::IkTarget;

namespace {

bool within_limits(const mimic::kinematics::KinematicChain& chain, const Eigen::VectorXd& q) {
  return (q.array() >= chain.lower_limits().array()).all() &&
         (q.array() <= chain.upper_limits().array()).all();
}

}  // namespace

TEST(PositionIk, ReachesRandomReachableTargetsWithinATenthOfAMillimetreInsideTheLimits) {
  const std::vector<std::tuple<std::string, std::string, std::string>> chains = {
      {"wam", "wam_base", "wam_tool"},
      {"icub", "root_link", "r_hand"},
      {"icub", "root_link", "l_hand"},
      {"hoap3", "body", "r_hand"},
      {"hoap3", "body", "l_hand"}};
  std::mt19937_64 rng(31);
  for (const auto& [robot, base, tip] : chains) {
    const auto chain = mimic::test::robot(robot).chain(base, tip);
    int reached = 0;
    const int trials = 100;
    for (int k = 0; k < trials; ++k) {
      IkTarget target;
      target.position = chain.forward(mimic::test::random_q(chain, rng)).translation();
      // From the middle of the limits (a posture unrelated to the target's).
      const Eigen::VectorXd q0 = 0.5 * (chain.lower_limits() + chain.upper_limits());
      const auto r = mimic::kinematics::solve_position_ik(chain, target, q0);
      EXPECT_TRUE(within_limits(chain, r.q)) << robot << " " << tip;
      EXPECT_NEAR((chain.forward(r.q).translation() - target.position).norm(), r.position_error,
                  1e-12);
      if (r.position_error < 1e-4) ++reached;
    }
    // Every target is reachable by construction; a start from which the local iteration is
    // trapped by the limits is followed by restarts.
    std::printf("%s %s -> %s: %d of %d targets within 0.1 mm\n", robot.c_str(), base.c_str(),
                tip.c_str(), reached, trials);
    EXPECT_EQ(reached, trials) << robot << " " << base << " -> " << tip;
  }
}

TEST(PositionIk, ReachesAPoseWithOrientationOnTheSevenDofWam) {
  const auto chain = mimic::test::robot("wam").chain("wam_base", "wam_tool");
  std::mt19937_64 rng(32);
  int reached = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q_goal = mimic::test::random_q(chain, rng);
    const Eigen::Isometry3d T = chain.forward(q_goal);
    IkTarget target;
    target.position = T.translation();
    target.orientation = Eigen::Quaterniond(T.linear());
    // Start near the goal posture's branch: a perturbed copy of it.
    Eigen::VectorXd q0 = q_goal + 0.3 * Eigen::VectorXd::Ones(7);
    q0 = q0.cwiseMax(chain.lower_limits()).cwiseMin(chain.upper_limits());
    const auto r = mimic::kinematics::solve_position_ik(chain, target, q0);
    if (r.position_error < 1e-4 && r.orientation_error < 1e-3) ++reached;
  }
  EXPECT_GE(reached, 18);
}

TEST(IkRefinement, LowersTheResidualOfTheDlsSolutionAndKeepsTheLimits) {
  const auto chain = mimic::test::robot("icub").chain("root_link", "r_hand");
  std::mt19937_64 rng(33);
  mimic::kinematics::IkOptions coarse;
  coarse.max_iterations = 5;  // a DLS solution that has not converged yet
  coarse.restarts = 0;
  int lowered = 0;
  for (int k = 0; k < 20; ++k) {
    IkTarget target;
    target.position = chain.forward(mimic::test::random_q(chain, rng)).translation();
    const Eigen::VectorXd q0 = 0.5 * (chain.lower_limits() + chain.upper_limits());
    const auto dls = mimic::kinematics::solve_position_ik(chain, target, q0, coarse);
    const auto refined = mimic::kinematics::refine_ik(chain, target, dls.q);
    EXPECT_NEAR(refined.initial_residual, dls.position_error, 1e-12);
    EXPECT_LE(refined.final_residual, refined.initial_residual);
    EXPECT_TRUE(within_limits(chain, refined.result.q));
    EXPECT_FALSE(refined.ceres_status.empty());
    if (refined.final_residual < 0.01 * refined.initial_residual) ++lowered;
  }
  EXPECT_GE(lowered, 15);
}

TEST(IkRefinement, AnUnreachableTargetEndsAtTheBoundedOptimumWithItsResidual) {
  // 2 m away from the HOAP-3's shoulder: no posture reaches it. The result is within the
  // limits and reports how far it stayed.
  const auto chain = mimic::test::robot("hoap3").chain("body", "r_hand");
  IkTarget target;
  target.position = Eigen::Vector3d(2.0, -0.111, 0.125);
  const auto dls = mimic::kinematics::solve_position_ik(chain, target, Eigen::VectorXd::Zero(4));
  EXPECT_FALSE(dls.converged);
  const auto refined = mimic::kinematics::refine_ik(chain, target, dls.q);
  EXPECT_FALSE(refined.result.converged);
  EXPECT_TRUE(within_limits(chain, refined.result.q));
  // The arm points at the target: the hand is the arm's length (0.282 m) short of it.
  EXPECT_NEAR(refined.final_residual, 2.0 - (-0.035) - 0.282, 1e-3);
}

TEST(PositionIk, RefusesAWrongSizeOrANonFiniteTarget) {
  const auto chain = mimic::test::robot("hoap3").chain("body", "r_hand");
  IkTarget target;
  EXPECT_THROW(mimic::kinematics::solve_position_ik(chain, target, Eigen::VectorXd::Zero(3)),
               mimic::Error);
  target.position(0) = std::nan("");
  EXPECT_THROW(mimic::kinematics::solve_position_ik(chain, target, Eigen::VectorXd::Zero(4)),
               mimic::Error);
}
