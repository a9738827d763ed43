#include "lwr_bandwidth.hpp"

#include <ceres/ceres.h>

#include <cmath>
#include <exception>
#include <optional>

#include "core/common/error.hpp"
#include "lwr_regression.hpp"

namespace mimic::lwr {

namespace {

/// The held-out residuals for one vector of log b; Ceres differentiates it numerically.
struct HeldOut {
  const LwrModel* model;
  const LwrConfig* config;
  Eigen::VectorXd sigma_x, inv_sigma_v;
  std::vector<Eigen::Index> points;  ///< E
  mutable LocalRegression regression;

  HeldOut(const LwrModel& m, const LwrConfig& c)
      : model(&m), config(&c), sigma_x(position_scale(m)), regression(m, c.ridge) {
    const Eigen::MatrixXd& v = m.velocities;
    const Eigen::VectorXd mean = v.rowwise().mean();
    const Eigen::VectorXd var =
        (v.colwise() - mean).rowwise().squaredNorm() / static_cast<double>(v.cols());
    inv_sigma_v = var.array().max(1e-300).sqrt().inverse();
    const Eigen::Index N = m.num_samples();
    const Eigen::Index count = std::min<Eigen::Index>(N, c.cv_points);
    for (Eigen::Index i = 0; i < count; ++i) points.push_back(i * N / count);
  }

  int num_residuals() const { return static_cast<int>(points.size()) * model->dim; }

  /// residuals: |E| x D, from widths h.
  void evaluate(const Eigen::VectorXd& h, double* residuals) const {
    regression.set_bandwidth(h);
    const int D = model->dim;
    const bool by_demo = config->cross_validation == CrossValidation::leave_one_demo_out &&
                         model->demo_first.size() > 2;
    Eigen::VectorXd v_hat(D), x_hat(D);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Eigen::Index e = points[k];
      Eigen::Index first = e, last = e + 1;
      if (by_demo) {
        const int m = model->demo_of(e);
        first = model->demo_first[static_cast<std::size_t>(m)];
        last = model->demo_first[static_cast<std::size_t>(m) + 1];
      }
      const auto r = regression.predict(model->positions.col(e), v_hat, x_hat, first, last);
      Eigen::Map<Eigen::VectorXd> out(residuals + k * static_cast<std::size_t>(D), D);
      if (!r.ok || !v_hat.allFinite())
        out.setConstant(10.0);  // a failed local fit: ten velocity deviations
      else
        out = (v_hat - model->velocities.col(e)).cwiseProduct(inv_sigma_v);
    }
  }

  bool operator()(double const* const* parameters, double* residuals) const {
    const Eigen::Map<const Eigen::VectorXd> u(parameters[0], model->dim);
    evaluate(widths(u, sigma_x), residuals);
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

double held_out_error(const LwrModel& m, const LwrConfig& c, const Eigen::VectorXd& h) {
  const HeldOut f(m, c);
  Eigen::VectorXd r(f.num_residuals());
  f.evaluate(h, r.data());
  return std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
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
  auto* functor = new HeldOut(m, c);
  const Eigen::VectorXd sigma = functor->sigma_x;
  const int residuals = functor->num_residuals();
  auto* cost = new ceres::DynamicNumericDiffCostFunction<HeldOut, ceres::FORWARD>(functor);
  cost->AddParameterBlock(D);
  cost->SetNumResiduals(residuals);
  const Eigen::VectorXd start_widths =
      Eigen::VectorXd::Constant(D, c.initial_bandwidth()).cwiseProduct(sigma);
  Eigen::VectorXd u =
      HeldOut::parameters_of(Eigen::VectorXd::Constant(D, std::log(c.initial_bandwidth())));
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, u.data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 30;
  options.function_tolerance = 1e-4;  // relative, of the held-out cost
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
  m.fit.initial_error = held_out_error(m, c, start_widths);
  Eigen::VectorXd fitted = HeldOut::widths(u, sigma);
  m.fit.final_error = held_out_error(m, c, fitted);
  if (!summary.IsSolutionUsable() || !fitted.allFinite() ||
      !(m.fit.final_error <= m.fit.initial_error)) {
    fitted = start_widths;  // keep the start if the fit did not improve it
    m.fit.final_error = m.fit.initial_error;
  }
  m.bandwidth = fitted;
}

}  // namespace mimic::lwr
