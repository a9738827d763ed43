// The chains' Jacobians against central finite differences of the forward kinematics.
#include <gtest/gtest.h>

#include "robot_test_support.hpp"

namespace {

// [ṗ; ω] = J q̇: column j is (p(q + h e_j) - p(q - h e_j)) / 2h and the rotation vector of
// R(q + h e_j) R(q - h e_j)ᵀ over 2h.
mimic::kinematics::Jacobian numeric_jacobian(const mimic::kinematics::KinematicChain& chain,
                                             const Eigen::VectorXd& q) {
  const double h = 1e-6;
  mimic::kinematics::Jacobian J(6, chain.num_joints());
  for (int j = 0; j < chain.num_joints(); ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp(j) += h;
    qm(j) -= h;
    const Eigen::Isometry3d Tp = chain.forward(qp), Tm = chain.forward(qm);
    J.col(j).head<3>() = (Tp.translation() - Tm.translation()) / (2 * h);
    const Eigen::AngleAxisd w(Tp.linear() * Tm.linear().transpose());
    J.col(j).tail<3>() = w.angle() * w.axis() / (2 * h);
  }
  return J;
}

}  // namespace

TEST(Jacobian, MatchesFiniteDifferencesOnEveryShippedChain) {
  const std::vector<std::tuple<std::string, std::string, std::string>> chains = {
      {"wam", "wam_base", "wam_tool"}, {"icub", "root_link", "r_hand"},
      {"icub", "root_link", "l_hand"}, {"icub", "chest", "l_hand"},
      {"hoap3", "body", "r_hand"},     {"hoap3", "body", "l_hand"}};
  std::mt19937_64 rng(11);
  for (const auto& [robot, base, tip] : chains) {
    const auto chain = mimic::test::robot(robot).chain(base, tip);
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXd q = mimic::test::random_q(chain, rng);
      const auto J = chain.jacobian(q);
      const auto N = numeric_jacobian(chain, q);
      EXPECT_LT((J - N).cwiseAbs().maxCoeff(), 1e-7)
          << robot << " " << base << " -> " << tip << "\n"
          << J << "\n\n"
          << N;
    }
  }
}

// J̇ q̇ is the derivative of J along the motion: (J(q + h q̇) - J(q - h q̇)) q̇ / 2h.
TEST(Jacobian, JacobianDotTimesQdotIsTheDerivativeAlongTheMotion) {
  std::mt19937_64 rng(12);
  for (const auto& [robot, base, tip] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"wam", "wam_base", "wam_tool"}, {"icub", "root_link", "r_hand"}}) {
    const auto chain = mimic::test::robot(robot).chain(base, tip);
    std::normal_distribution<double> speed(0.0, 1.0);
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd q = mimic::test::random_q(chain, rng);
      Eigen::VectorXd qd(chain.num_joints());
      for (Eigen::Index j = 0; j < qd.size(); ++j) qd(j) = speed(rng);
      const double h = 1e-6;
      const Eigen::VectorXd numeric =
          (chain.jacobian(q + h * qd) - chain.jacobian(q - h * qd)) * qd / (2 * h);
      const Eigen::Matrix<double, 6, 1> analytic = chain.jacobian_dot_qdot(q, qd);
      EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6 * (1 + numeric.norm()))
          << robot << "\n"
          << analytic.transpose() << "\n"
          << numeric.transpose();
    }
  }
}
