#include "hmm_state_space.hpp"

#include <Eigen/Cholesky>
#include <string>

#include "core/common/error.hpp"
#include "core/math/linear_systems.hpp"
#include "hmm_fit.hpp"

namespace mimic::hmm {

sdk::LinearState linear_state(const HmmModel& model, const Retrieval& retrieval,
                              const HmmConfig& config, int i) {
  const int D = model.dim;
  const math::Gaussian& g = retrieval.states()[static_cast<std::size_t>(i)];
  const math::BasicSystem basic = math::basic_system(g, D);  // Eq. (2)
  sdk::LinearState s;
  s.weight = model.occupancy(i);
  s.mean = g.mean;
  s.covariance = g.covariance;
  s.A = basic.A;
  s.b = basic.b;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(D, D);
  s.P = Eigen::MatrixXd::Zero(D, D);
  s.Q = Eigen::MatrixXd::Zero(D, D);
  if (retrieval.terminal(i)) {
    const auto& t = retrieval.terminal_systems()[static_cast<std::size_t>(i)];
    s.r = model.goal;
    if (config.target_position == TargetPosition::gmr_on_velocity) {
      s.Q = t.A_inverse;
    } else if (config.target_position == TargetPosition::gmr_on_desired_velocity) {
      s.P = I;
      s.r.setZero();
    }
    return s;
  }
  // GMR of x given ẋ for this state (Appendix A): M' = Σ^xẋ (Σ^ẋ)⁻¹, v' = μ^x - M' μ^ẋ.
  const Eigen::MatrixXd Sxv = g.covariance.topRightCorner(D, D);
  const Eigen::MatrixXd Svv = g.covariance.bottomRightCorner(D, D);
  const Eigen::LLT<Eigen::MatrixXd> llt(Svv);
  if (llt.info() != Eigen::Success)
    throw Error("state " + std::to_string(i + 1) + ": Σ^ẋ is not positive definite",
                ErrorKind::numeric);
  const Eigen::MatrixXd Mp = llt.solve(Sxv.transpose()).transpose();
  const Eigen::VectorXd vp = g.mean.head(D) - Mp * g.mean.tail(D);
  switch (config.target_position) {
    case TargetPosition::gmr_on_velocity:
      s.Q = Mp;
      s.r = vp;
      break;
    case TargetPosition::gmr_on_desired_velocity:
      s.P = Mp * basic.A;
      s.r = Mp * basic.b + vp;
      break;
    case TargetPosition::weighted_centers:
      s.r = g.mean.head(D);
      break;
  }
  return s;
}

double trajectory_log_likelihood(const HmmModel& model, const Demonstration& trajectory) {
  if (trajectory.dim() != model.dim)
    throw Error("trajectory has dimension " + std::to_string(trajectory.dim()) +
                " but the model has D = " + std::to_string(model.dim));
  if (!trajectory.position.allFinite() || !trajectory.velocity.allFinite())
    throw Error("trajectory is not finite");
  DemoSet one;
  one.demos.push_back(trajectory);
  return math::hmm_log_likelihood(model.hmm, joint_sequences(one));
}

}  // namespace mimic::hmm
