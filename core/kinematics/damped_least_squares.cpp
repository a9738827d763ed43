#include "core/kinematics/damped_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace mimic::kinematics {

namespace {

/// The task dimension, once task_dim, num_joints and the options are known to be valid (before
/// any member sized by it is built).
int checked_task_dim(int task_dim, int num_joints, const DlsOptions& options) {
  if (task_dim < 1 || task_dim > 6 || num_joints < 1)
    throw Error("damped least squares: task dimension " + std::to_string(task_dim) +
                    " (need 1..6) and " + std::to_string(num_joints) + " joints (need >= 1)",
                ErrorKind::argument);
  if (!(options.max_damping >= 0) || !(options.singular_region >= 0) ||
      !std::isfinite(options.max_damping) || !std::isfinite(options.singular_region))
    throw Error("damped least squares: max_damping and singular_region must be finite and >= 0",
                ErrorKind::argument);
  return task_dim;
}

}  // namespace

DampedLeastSquares::DampedLeastSquares(int task_dim, int num_joints, DlsOptions options)
    : m_(checked_task_dim(task_dim, num_joints, options)),
      n_(num_joints),
      options_(options),
      JJt_(TaskMatrix::Zero(m_, m_)),
      eig_(m_),
      gains_(TaskVector::Zero(m_)),
      work_m_(TaskVector::Zero(m_)),
      work_m2_(TaskVector::Zero(m_)),
      work_n_(Eigen::VectorXd::Zero(n_)) {}

bool DampedLeastSquares::solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                               const Eigen::Ref<const Eigen::VectorXd>& xdot,
                               const Eigen::VectorXd* qdot0, Eigen::Ref<Eigen::VectorXd> qdot) {
  if (J.rows() != m_ || J.cols() != n_ || xdot.size() != m_ || qdot.size() != n_ ||
      (qdot0 != nullptr && qdot0->size() != n_) || !J.allFinite() || !xdot.allFinite())
    return false;
  JJt_.noalias() = J.lazyProduct(J.transpose());  // coefficient-wise: no GEMM blocking buffers
  eig_.compute(JJt_);                             // eigenvalues σ_i² in increasing order
  const auto& sigma2 = eig_.eigenvalues();
  sigma_min_ = std::sqrt(std::max(0.0, sigma2(0)));
  const double eps = options_.singular_region;
  const double lambda2 = sigma_min_ >= eps || eps == 0
                             ? 0.0
                             : (1.0 - (sigma_min_ / eps) * (sigma_min_ / eps)) *
                                   options_.max_damping * options_.max_damping;
  lambda_ = std::sqrt(lambda2);
  // A direction whose σ² is rounding noise against the largest counts as singular.
  const double tiny = 1e-14 * std::max(sigma2(m_ - 1), 1e-300);
  for (Eigen::Index i = 0; i < m_; ++i) {
    const double d = std::max(0.0, sigma2(i)) + lambda2;
    gains_(i) = d > tiny ? 1.0 / d : 0.0;
  }
  const auto& U = eig_.eigenvectors();
  // q̇ = Jᵀ U diag(gains) Uᵀ ẋ
  work_m_.noalias() = U.transpose() * xdot;
  work_m_.array() *= gains_.array();
  work_m2_.noalias() = U * work_m_;
  qdot.noalias() = J.transpose() * work_m2_;
  if (qdot0 != nullptr) {
    // (I - J# J) q̇₀ = q̇₀ - Jᵀ U diag(gains) Uᵀ J q̇₀
    work_m2_.noalias() = J * (*qdot0);
    work_m_.noalias() = U.transpose() * work_m2_;
    work_m_.array() *= gains_.array();
    work_m2_.noalias() = U * work_m_;
    work_n_ = *qdot0;
    work_n_.noalias() -= J.transpose() * work_m2_;
    qdot += work_n_;
  }
  return true;
}

bool rest_posture_velocity(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& q_rest, double gain,
                           Eigen::Ref<Eigen::VectorXd> qdot0) noexcept {
  if (q_rest.size() != q.size() || qdot0.size() != q.size()) return false;
  qdot0.noalias() = gain * (q_rest - q);
  return true;
}

bool joint_limit_avoidance_velocity(const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& lower,
                                    const Eigen::Ref<const Eigen::VectorXd>& upper, double gain,
                                    Eigen::Ref<Eigen::VectorXd> qdot0) noexcept {
  if (lower.size() != q.size() || upper.size() != q.size() || qdot0.size() != q.size())
    return false;
  const double n = static_cast<double>(q.size());
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    const double range = upper(j) - lower(j);
    const double centre = 0.5 * (lower(j) + upper(j));
    qdot0(j) = std::isfinite(range) && range > 0
                   ? -gain * (q(j) - centre) / (n * range * range)  // -gain ∂H/∂q_j
                   : 0.0;
  }
  return true;
}

}  // namespace mimic::kinematics
