// Learning the attractor centres of Appendix B with Ceres.
//
// For every training sample n (N = Σ_m T_m), with τ_n its time since its demonstration began,
//   x̂_n = ẍ_n / κP + ẋ_n κV / κP + x_n         the attractor that explains its acceleration
//   h_n = h(τ_n)                                  the kernel weights of the canonical system
// and the centres minimise Σ_n ||Σ_i h_ni μ_i^x - x̂_n||² + λ Σ_i ||μ_i^x||², the least squares
// Φ = (HᵀH + λI)⁻¹ HᵀX̂ of the paper (λ = 0 is its pseudo-inverse). The problem separates by
// dimension: dimension d's K centre coordinates φ_d minimise ||H φ_d - x̂_d||² + λ ||φ_d||².
// Ceres solves it as D residual blocks of N residuals (plus K for the ridge), each over one
// parameter block of K coordinates with the constant analytic Jacobian H, by sparse normal
// Cholesky: JᵀJ is D diagonal blocks HᵀH + λI of K x K (issue 13: N blocks of D residuals over
// the K centres and a dense QR of the whole (N D) x (K D) Jacobian cost 2.9 ms of a 603-sample
// fit). The problem is linear, so one Gauss-Newton step reaches the minimum. ẍ comes from
// central differences of the demonstrated velocities. In discrete mode the last centre is by
// default the goal, the demonstrations' mean final position, held fixed (goal =
// "demonstrations"), as are the centres of kernels no sample activates.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/common/error.hpp"
#include "core/signal/differentiation.hpp"
#include "dmp_model.hpp"

namespace mimic::dmp {

namespace {

/// r = H φ - x̂ (N residuals) over the K coordinates φ of one dimension, and with a ridge
/// √λ φ (K more); the Jacobian is the constant [H; √λ I], kept row-major as Ceres reads it.
class DimensionResidual final : public ceres::CostFunction {
 public:
  DimensionResidual(const Eigen::MatrixXd& H, Eigen::VectorXd target, double sqrt_lambda)
      : target_(std::move(target)) {
    const Eigen::Index N = H.rows(), K = H.cols();
    const Eigen::Index rows = N + (sqrt_lambda > 0 ? K : 0);
    jacobian_.setZero(rows, K);
    jacobian_.topRows(N) = H;
    if (sqrt_lambda > 0) jacobian_.bottomRows(K).diagonal().setConstant(sqrt_lambda);
    set_num_residuals(static_cast<int>(rows));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(K));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Index N = target_.size(), K = jacobian_.cols();
    const Eigen::Map<const Eigen::VectorXd> phi(parameters[0], K);
    Eigen::Map<Eigen::VectorXd> r(residuals, jacobian_.rows());
    r.noalias() = jacobian_ * phi;
    r.head(N) -= target_;
    if (jacobians && jacobians[0])
      std::copy(jacobian_.data(), jacobian_.data() + jacobian_.size(), jacobians[0]);
    return true;
  }

 private:
  Eigen::VectorXd target_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian_;
};

}  // namespace

DmpModel fit_model(const DemoSet& demos, const DmpConfig& config, const sdk::Host& host) {
  if (demos.empty()) throw Error("no demonstrations", ErrorKind::argument);
  DmpModel m;
  m.dim = demos.dim();
  const int K = config.num_basis;
  const int D = m.dim;
  m.kv = config.kv;
  m.kp = config.kv * config.kv / 4.0;  // critically damped

  double duration = 0.0;
  for (const auto& d : demos.demos) {
    if (d.length() < 3)
      throw Error(d.label + ": a DMP needs at least 3 samples per demonstration (accelerations)",
                  ErrorKind::argument);
    duration += d.t(d.length() - 1) - d.t(0);
  }
  duration /= static_cast<double>(demos.size());
  if (!(duration > 0)) throw Error("the demonstrations last 0 s", ErrorKind::argument);

  Phase& p = m.phase;
  p.mode = config.mode;
  p.spacing = config.spacing;
  p.K = K;
  p.width = config.width;
  p.duration = duration;
  p.period = config.mode == Mode::periodic ? config.period : 1.0;
  p.alpha = config.alpha > 0 ? config.alpha : -std::log(config.final_phase) / duration;

  // H (N x K) and X̂ (D x N).
  const Eigen::Index N = demos.total_length();
  Eigen::MatrixXd H(N, K), attractors(D, N);
  Eigen::Index n = 0;
  for (const auto& d : demos.demos) {
    const Eigen::MatrixXd acceleration = central_differences(d.velocity, d.t);
    for (Eigen::Index k = 0; k < d.length(); ++k, ++n) {
      Eigen::VectorXd h(K);
      p.weights(d.t(k) - d.t(0), h);
      H.row(n) = h.transpose();
      attractors.col(n) =
          acceleration.col(k) / m.kp + d.velocity.col(k) * m.kv / m.kp + d.position.col(k);
    }
  }
  m.num_samples = N;

  // Initial centres: the h-weighted means of the attractors (exact when kernels do not overlap).
  m.centers = attractors * H;
  const Eigen::VectorXd mass = H.colwise().sum().transpose();
  for (int i = 0; i < K; ++i) m.centers.col(i) /= std::max(mass(i), 1e-300);

  // The centres to hold: kernels no sample activates keep their initial centre, and in
  // discrete mode the goal g of a DMP, the last attractor, is the mean final position.
  std::vector<int> held;
  for (int i = 0; i < K; ++i)
    if (mass(i) < 1e-12) held.push_back(i);
  if (config.goal_from_demos && config.mode == Mode::discrete) {
    m.centers.col(K - 1).setZero();
    for (const auto& d : demos.demos) m.centers.col(K - 1) += d.position.col(d.length() - 1);
    m.centers.col(K - 1) /= static_cast<double>(demos.size());
    if (held.empty() || held.back() != K - 1) held.push_back(K - 1);
  }
  // φ_d, the d-th coordinate of every centre: column d of Φ (K x D).
  Eigen::MatrixXd phi = m.centers.transpose();
  const double sqrt_lambda =
      config.ridge > 0 ? std::sqrt(config.ridge * (H.transpose() * H).diagonal().mean()) : 0.0;
  ceres::Problem problem;
  for (int d = 0; d < D; ++d) {
    double* block = phi.col(d).data();
    problem.AddResidualBlock(new DimensionResidual(H, attractors.row(d).transpose(), sqrt_lambda),
                             nullptr, block);
    if (static_cast<int>(held.size()) == K)
      problem.SetParameterBlockConstant(block);
    else if (!held.empty())
      problem.SetManifold(block, new ceres::SubsetManifold(K, held));
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 10;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  m.centers = phi.transpose();
  if (!summary.IsSolutionUsable() || !m.centers.allFinite())
    throw Error("DMP least squares (Ceres) failed: " + summary.message, ErrorKind::numeric);
  m.solver_iterations = static_cast<int>(summary.iterations.size());
  m.residual_rms = std::sqrt((H * m.centers.transpose() - attractors.transpose()).squaredNorm() /
                             static_cast<double>(N));
  host.progress("least_squares", 1, 1, m.residual_rms);
  return m;
}

}  // namespace mimic::dmp
