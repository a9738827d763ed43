// Learning the attractor centres of Appendix B with Ceres.
//
// For every training sample n (N = Σ_m T_m), with τ_n its time since its demonstration began,
//   x̂_n = ẍ_n / κP + ẋ_n κV / κP + x_n         the attractor that explains its acceleration
//   h_n = h(τ_n)                                  the kernel weights of the canonical system
// and the centres minimise Σ_n ||Σ_i h_ni μ_i^x - x̂_n||² + λ Σ_i ||μ_i^x||², the least squares
// Φ = (HᵀH + λI)⁻¹ HᵀX̂ of the paper (λ = 0 is its pseudo-inverse). Ceres solves it with one
// residual block of D residuals per sample over the K centre blocks (analytic Jacobian h_ni I);
// the problem is linear, so one Gauss-Newton step reaches the minimum. ẍ comes from central
// differences of the demonstrated velocities. In discrete mode the last centre is by default the
// goal, the demonstrations' mean final position, held fixed (goal = "demonstrations").
#include <ceres/ceres.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/signal/differentiation.hpp"
#include "dmp_model.hpp"

namespace mimic::dmp {

namespace {

/// r = Σ_i h_i μ_i - x̂ (D residuals), parameters: the K centres μ_i (D each).
class AttractorResidual final : public ceres::CostFunction {
 public:
  AttractorResidual(Eigen::VectorXd h, Eigen::VectorXd target)
      : h_(std::move(h)), target_(std::move(target)) {
    set_num_residuals(static_cast<int>(target_.size()));
    for (Eigen::Index i = 0; i < h_.size(); ++i)
      mutable_parameter_block_sizes()->push_back(static_cast<int>(target_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const auto D = target_.size();
    Eigen::Map<Eigen::VectorXd> r(residuals, D);
    r = -target_;
    for (Eigen::Index i = 0; i < h_.size(); ++i)
      r += h_(i) * Eigen::Map<const Eigen::VectorXd>(parameters[i], D);
    if (jacobians)
      for (Eigen::Index i = 0; i < h_.size(); ++i)
        if (jacobians[i]) {
          Eigen::Map<Eigen::MatrixXd> J(jacobians[i], D, D);  // square: row/column major agree
          J.setZero();
          J.diagonal().setConstant(h_(i));
        }
    return true;
  }

 private:
  Eigen::VectorXd h_, target_;
};

/// r = √λ μ (D residuals), the ridge.
class RidgeResidual final : public ceres::CostFunction {
 public:
  RidgeResidual(int D, double sqrt_lambda) : D_(D), s_(sqrt_lambda) {
    set_num_residuals(D);
    mutable_parameter_block_sizes()->push_back(D);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int d = 0; d < D_; ++d) residuals[d] = s_ * parameters[0][d];
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::MatrixXd> J(jacobians[0], D_, D_);
      J.setZero();
      J.diagonal().setConstant(s_);
    }
    return true;
  }

 private:
  int D_;
  double s_;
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

  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  for (n = 0; n < N; ++n) {
    std::vector<double*> blocks;
    for (int i = 0; i < K; ++i) blocks.push_back(m.centers.col(i).data());
    problem.AddResidualBlock(new AttractorResidual(H.row(n).transpose(), attractors.col(n)),
                             nullptr, blocks);
  }
  if (config.ridge > 0) {
    const double lambda = config.ridge * (H.transpose() * H).diagonal().mean();
    for (int i = 0; i < K; ++i) {
      problem.AddResidualBlock(new RidgeResidual(D, std::sqrt(lambda)), nullptr,
                               m.centers.col(i).data());
    }
  }
  for (int i = 0; i < K; ++i)
    if (mass(i) < 1e-12)  // a kernel no sample activates: keep its initial centre
      problem.SetParameterBlockConstant(m.centers.col(i).data());
  if (config.goal_from_demos && config.mode == Mode::discrete) {
    // The goal g of a DMP: the last attractor, held at the mean final position.
    m.centers.col(K - 1).setZero();
    for (const auto& d : demos.demos) m.centers.col(K - 1) += d.position.col(d.length() - 1);
    m.centers.col(K - 1) /= static_cast<double>(demos.size());
    problem.SetParameterBlockConstant(m.centers.col(K - 1).data());
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 10;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable() || !m.centers.allFinite())
    throw Error("DMP least squares (Ceres) failed: " + summary.message, ErrorKind::numeric);
  m.solver_iterations = static_cast<int>(summary.iterations.size());
  m.residual_rms = std::sqrt((H * m.centers.transpose() - attractors.transpose()).squaredNorm() /
                             static_cast<double>(N));
  host.progress("least_squares", 1, 1, m.residual_rms);
  return m;
}

}  // namespace mimic::dmp
