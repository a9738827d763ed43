// Task-space control by damped least squares with a null-space term (Sec. V: "a damped least
// square inverse kinematics solution with optimization in the null space of the Jacobian
// matrix"). For a task Jacobian J (m x n, m <= 6) with SVD J = U S Vᵀ:
//
//   q̇ = J# ẋ + (I - J# J) q̇₀,     J# = Jᵀ (J Jᵀ + λ² I)⁻¹ = Σ_i σ_i / (σ_i² + λ²) v_i u_iᵀ
//
// (Nakamura & Hanafusa 1986; Wampler 1986). The same formula serves velocity commands (ẋ a
// velocity) and acceleration commands (ẋ := ẍ - J̇ q̇, q̇₀ a joint acceleration).
//
// Damping adapted near singularities (the rule of Maciejewski & Klein 1988, with the smallest
// singular value computed exactly rather than estimated):
//
//   λ² = 0                                  if σ_min >= ε
//   λ² = (1 - (σ_min / ε)²) λ_max²          otherwise
//
// so away from singularities J# is the exact pseudo-inverse and I - J# J the exact null-space
// projector (the null-space term then does not move the task), and near one every gain
// σ / (σ² + λ²) stays finite (at most 1 / (2λ) as σ -> 0, where λ -> λ_max): the joint
// velocities stay bounded at and near the singularity, at the price of a task error there.
// σ_min is the m-th singular value (0 when J has rank < m).
//
// Computed from the eigen-decomposition J Jᵀ = U diag(σ_i²) Uᵀ (m x m, so no n x n work):
// J# = Jᵀ U diag(1 / (σ_i² + λ²)) Uᵀ, where a direction with σ_i² + λ² = 0 (a singular
// direction with no damping) is dropped, as the pseudo-inverse does.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace mimic::kinematics {

struct DlsOptions {
  double max_damping = 0.05;      ///< λ_max (in the task's units, m or rad)
  double singular_region = 0.05;  ///< ε: damping starts when σ_min falls below it
};

/// Solver for one task size m and joint count n; holds its SVD workspace so that solve() does
/// not allocate.
class DampedLeastSquares {
 public:
  /// task_dim m in [1, 6] and num_joints n >= 1; throws mimic::Error (argument) otherwise or on
  /// options that are not finite and >= 0.
  DampedLeastSquares(int task_dim, int num_joints, DlsOptions options = {});

  /// q̇ = J# ẋ + (I - J# J) q̇₀ into qdot. J: m x n, xdot: m, qdot0: n or nullptr (no
  /// null-space term), qdot: n. Returns false (qdot untouched) if the sizes are wrong or J
  /// or ẋ is not finite. No allocation.
  bool solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
             const Eigen::Ref<const Eigen::VectorXd>& xdot, const Eigen::VectorXd* qdot0,
             Eigen::Ref<Eigen::VectorXd> qdot);

  double damping() const noexcept { return lambda_; }                ///< λ of the last solve
  double min_singular_value() const noexcept { return sigma_min_; }  ///< σ_min of the last solve

 private:
  int m_, n_;
  DlsOptions options_;
  // m <= 6: task-sized storage lives inside the object (Eigen's fixed capacity), so the
  // eigen-solver's own workspace needs no heap either.
  using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  TaskMatrix JJt_;                                 // J Jᵀ, m x m
  Eigen::SelfAdjointEigenSolver<TaskMatrix> eig_;  // of J Jᵀ
  TaskVector gains_;                               // 1 / (σ_i² + λ²), m
  TaskVector work_m_, work_m2_;
  Eigen::VectorXd work_n_;
  double lambda_ = 0, sigma_min_ = 0;
};

/// Null-space task toward a rest posture into qdot0: q̇₀ = gain (q_rest - q). Returns false
/// (qdot0 untouched) unless all three have one size. No allocation.
bool rest_posture_velocity(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& q_rest, double gain,
                           Eigen::Ref<Eigen::VectorXd> qdot0) noexcept;

/// Null-space task away from the joint limits (Liégeois 1977) into qdot0: q̇₀ = -gain ∂H/∂q with
/// H(q) = 1/(2n) Σ_j ((q_j - c_j) / (u_j - l_j))², c_j the middle of [l_j, u_j]; joints without
/// finite limits are left alone (q̇₀_j = 0). Returns false (qdot0 untouched) unless all have one
/// size. No allocation.
bool joint_limit_avoidance_velocity(const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& lower,
                                    const Eigen::Ref<const Eigen::VectorXd>& upper, double gain,
                                    Eigen::Ref<Eigen::VectorXd> qdot0) noexcept;

}  // namespace mimic::kinematics
