#include "lwr_bandwidth.hpp"

#include <ceres/ceres.h>

#include <cmath>
#include <exception>
#include <optional>

#include "core/common/error.hpp"
#include "lwr_regression.hpp"

namespace mimic::lwr {

namespace {

/// The held-out residuals r(u) of the bandwidth fit and their analytic Jacobian (Ceres's cost
/// function): r_e = (ẋ̂(x_e) - ẋ_e) / σ_ẋ over the points E, each predicted without its own
/// demonstration (or without itself), with widths h(u) (widths() below). The Jacobian comes
/// from LocalRegression::velocity_width_gradient, one more pass per point instead of the D more
/// predictions a numerical derivative needs.
class HeldOut final : public ceres::CostFunction {
 public:
  Eigen::VectorXd sigma_x;

  HeldOut(const LwrModel& m, const LwrConfig& c)
      : sigma_x(position_scale(m)),
        model_(&m),
        by_demo_(c.cross_validation == CrossValidation::leave_one_demo_out &&
                 m.demo_first.size() > 2),
        regression_(m, c.ridge),
        v_hat_(m.dim),
        x_hat_(m.dim),
        dv_dlogh_(m.dim, m.dim) {
    const Eigen::MatrixXd& v = m.velocities;
    const Eigen::VectorXd mean = v.rowwise().mean();
    const Eigen::VectorXd var =
        (v.colwise() - mean).rowwise().squaredNorm() / static_cast<double>(v.cols());
    inv_sigma_v_ = var.array().max(1e-300).sqrt().inverse();
    const Eigen::Index N = m.num_samples();
    const Eigen::Index count = std::min<Eigen::Index>(N, c.cv_points);
    for (Eigen::Index i = 0; i < count; ++i) points_.push_back(i * N / count);
    set_num_residuals(static_cast<int>(points_.size()) * m.dim);
    mutable_parameter_block_sizes()->push_back(m.dim);
  }

  /// residuals: |E| x D, from widths h; jacobian (row-major |E| D x D, or null): ∂r/∂log h.
  void evaluate(const Eigen::VectorXd& h, double* residuals, double* jacobian) const {
    regression_.set_bandwidth(h);
    const int D = model_->dim;
    for (std::size_t k = 0; k < points_.size(); ++k) {
      const Eigen::Index e = points_[k];
      Eigen::Index first = e, last = e + 1;
      if (by_demo_) {
        const int m = model_->demo_of(e);
        first = model_->demo_first[static_cast<std::size_t>(m)];
        last = model_->demo_first[static_cast<std::size_t>(m) + 1];
      }
      const auto r = regression_.predict(model_->positions.col(e), v_hat_, x_hat_, first, last);
      Eigen::Map<Eigen::VectorXd> out(residuals + k * static_cast<std::size_t>(D), D);
      const bool ok = r.ok && v_hat_.allFinite();
      if (!ok)
        out.setConstant(10.0);  // a failed local fit: ten velocity deviations, flat in h
      else
        out = (v_hat_ - model_->velocities.col(e)).cwiseProduct(inv_sigma_v_);
      if (jacobian == nullptr) continue;
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
          jacobian + k * static_cast<std::size_t>(D * D), D, D);
      if (!ok) {
        J.setZero();
        continue;
      }
      regression_.velocity_width_gradient(dv_dlogh_);
      J = inv_sigma_v_.asDiagonal() * dv_dlogh_;
    }
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int D = model_->dim;
    const Eigen::Map<const Eigen::VectorXd> u(parameters[0], D);
    double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
    evaluate(widths(u, sigma_x), residuals, jacobian);
    if (jacobian != nullptr) {
      // ∂log h_d/∂u_d = half (1 - tanh² u_d): scales column d.
      const Eigen::ArrayXd dlogh_du = kLogHalf * (1.0 - u.array().tanh().square());
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
          jacobian, num_residuals(), D);
      J = J * dlogh_du.matrix().asDiagonal();
    }
    return true;
  }

  /// The widths of unconstrained parameters u: log(b_d) = mid + half tanh(u_d), so b stays in
  /// [0.01, 10] standard deviations without bounds in the solver (bounds made Ceres evaluate
  /// the Jacobian about seven times per iteration).
  static Eigen::VectorXd widths(const Eigen::VectorXd& u, const Eigen::VectorXd& sigma) {
    return (kLogMid + kLogHalf * u.array().tanh()).exp().matrix().cwiseProduct(sigma);
  }
  static Eigen::VectorXd parameters_of(const Eigen::VectorXd& log_b) {
    return ((log_b.array() - kLogMid) / kLogHalf).max(-1 + 1e-9).min(1 - 1e-9).atanh().matrix();
  }
  // log 0.01 and log 10: the centre and half-width of the range of log b.
  static constexpr double kLogMid = 0.5 * (-4.605170185988091 + 2.302585092994046);
  static constexpr double kLogHalf = 0.5 * (2.302585092994046 + 4.605170185988091);

 private:
  const LwrModel* model_;
  bool by_demo_;
  Eigen::VectorXd inv_sigma_v_;
  std::vector<Eigen::Index> points_;  ///< E
  mutable LocalRegression regression_;
  mutable Eigen::VectorXd v_hat_, x_hat_;
  mutable Eigen::MatrixXd dv_dlogh_;
};

}  // namespace

Eigen::VectorXd position_scale(const LwrModel& m) {
  const Eigen::MatrixXd& x = m.positions;
  const Eigen::VectorXd mean = x.rowwise().mean();
  const Eigen::VectorXd var =
      (x.colwise() - mean).rowwise().squaredNorm() / static_cast<double>(x.cols());
  const double floor = 1e-9 * std::max(1.0, var.maxCoeff());
  return var.array().max(floor * floor).sqrt();
}

namespace {

/// Reports each Ceres iteration through the host's progress log. An exception from the report
/// (the host asked for a stop) never crosses Ceres: the solve is aborted and it is rethrown
/// after Solve returns.
class ProgressCallback final : public ceres::IterationCallback {
 public:
  ProgressCallback(const std::function<void(int, int, double)>& report, int max_iterations)
      : report_(report), max_(max_iterations) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    try {
      report_(s.iteration, max_, std::sqrt(2.0 * s.cost));
    } catch (...) {
      error_ = std::current_exception();
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  const std::function<void(int, int, double)>& report_;
  int max_;
  std::exception_ptr error_;
};

}  // namespace

void fit_bandwidth(LwrModel& m, const LwrConfig& c,
                   const std::function<void(int, int, double)>& progress) {
  const int D = m.dim;
  auto* cost = new HeldOut(m, c);
  const Eigen::VectorXd sigma = cost->sigma_x;
  const double residuals = cost->num_residuals();
  const Eigen::VectorXd start_widths =
      Eigen::VectorXd::Constant(D, c.initial_bandwidth()).cwiseProduct(sigma);
  Eigen::VectorXd u =
      HeldOut::parameters_of(Eigen::VectorXd::Constant(D, std::log(c.initial_bandwidth())));
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, u.data());  // the problem owns it
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 30;
  options.function_tolerance = 1e-3;  // relative, of the held-out cost
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  std::optional<ProgressCallback> callback;
  if (progress) {
    callback.emplace(progress, options.max_num_iterations);
    options.callbacks.push_back(&*callback);  // Ceres does not own its callbacks
  }
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (callback) callback->rethrow();
  m.fit.fitted = true;
  m.fit.cross_validation = c.cross_validation == CrossValidation::leave_one_demo_out
                               ? "leave_one_demo_out"
                               : "leave_one_out";
  m.fit.iterations = static_cast<int>(summary.iterations.size());
  // Ceres's cost is ½ Σ r²: the held-out RMS error is √(2 cost / |r|), at the start and at the
  // returned widths (no further evaluation).
  const auto rms = [&](double cost) { return std::sqrt(2.0 * cost / residuals); };
  m.fit.initial_error = rms(summary.initial_cost);
  Eigen::VectorXd fitted = HeldOut::widths(u, sigma);
  m.fit.final_error = rms(summary.final_cost);
  if (!summary.IsSolutionUsable() || !fitted.allFinite() ||
      !(m.fit.final_error <= m.fit.initial_error)) {
    fitted = start_widths;  // keep the start if the fit did not improve it
    m.fit.final_error = m.fit.initial_error;
  }
  m.bandwidth = fitted;
}

}  // namespace mimic::lwr
