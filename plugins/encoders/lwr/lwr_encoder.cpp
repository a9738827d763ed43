// The `lwr` encoder plugin: memory-based Locally Weighted Regression, the LWR baseline of
// Sec. III-B. Fitting stores the demonstrations (and, with bandwidth = "fit", fits the kernel
// widths with Ceres); every step regresses ẋ̂ and x̂ from all of them (lwr_regression.hpp).
#include <limits>
#include <optional>

#include "core/common/error.hpp"
#include "core/math/likelihood_bounds.hpp"
#include "core/sdk/boundary.hpp"
#include "core/sdk/model_encoder.hpp"
#include "lwr_bandwidth.hpp"
#include "lwr_config.hpp"
#include "lwr_model.hpp"
#include "lwr_regression.hpp"

namespace mimic::lwr {

class LwrEncoder final : public sdk::ModelEncoder<LwrModel> {
 public:
  static constexpr mimic_capabilities kProvides =
      MIMIC_CAP_TARGET_POSITION | MIMIC_CAP_TARGET_VELOCITY | MIMIC_CAP_LOG_LIKELIHOOD;

  explicit LwrEncoder(const sdk::Config& c)
      : ModelEncoder(kModelFormat, kModelVersion), config_(parse_config(c)) {}

  void fit(const DemoSet& demos, const sdk::Host& host) override {
    LwrModel m;
    m.dim = demos.dim();
    m.positions = demos.all_positions();
    m.velocities = demos.all_velocities();
    if (m.num_samples() < 2) throw Error("LWR needs at least 2 samples", ErrorKind::argument);
    // demo_first: 0, T_1, T_1 + T_2, ..., N
    int first = 0;
    for (const auto& d : demos.demos) {
      m.demo_first.push_back(first);
      first += static_cast<int>(d.length());
    }
    m.demo_first.push_back(first);
    m.bandwidth = config_.initial_bandwidth() * position_scale(m);
    if (config_.fit_bandwidth()) {
      fit_bandwidth(m, config_, [&](int iteration, int max_iterations, double cost) {
        host.progress("bandwidth fit (Ceres iteration)", iteration, max_iterations, cost);
      });
      host.progress("bandwidth fit done (held-out error)", 1, 1, m.fit.final_error);
    }
    m.workspace = sdk::workspace_box(config_.box, demos);
    m.log_likelihood_min = likelihood_min(m);
    use(std::move(m));
  }

  mimic_status step(const mimic_state& now, double, mimic_target& out,
                    mimic_error* err) noexcept override {
    if (!model_) return sdk::fail(err, MIMIC_E_STATE, "lwr", "step before fit or load");
    if (const auto s = sdk::read_position(now, out, model_->dim, x_, "lwr", err); s != MIMIC_OK)
      return s;
    const auto r = regression_->predict(x_, v_hat_, x_hat_);
    if (!r.ok || !v_hat_.allFinite() || !x_hat_.allFinite())
      return sdk::fail(err, MIMIC_E_NUMERIC, "lwr", "step: the local regression is singular");
    out.valid = 0;
    sdk::write_position_velocity(out, x_hat_, v_hat_);
    sdk::write_log_likelihood(out, r.log_likelihood,
                              std::min(model_->log_likelihood_min, log_peak_ - 1.0), log_peak_);
    return MIMIC_OK;
  }

  std::string inspect() const override {
    nlohmann::json j = model_to_json(model());
    j.erase("positions");  // the data are in demos.csv already
    j.erase("velocities");
    j["gaussians"] = nlohmann::json::array();
    j["log_likelihood_max"] = log_peak_;
    return j.dump(1);
  }

 private:
  nlohmann::json to_json(const LwrModel& m) const override { return model_to_json(m); }
  LwrModel from_json(const nlohmann::json& j) const override { return model_from_json(j); }
  int num_components(const LwrModel& m) const override { return static_cast<int>(m.num_samples()); }

  /// L_min of Eq. (4): the lowest L(x) = max_n log N(x; x_n, diag(h²)) over W.
  static double likelihood_min(const LwrModel& m) {
    const Eigen::MatrixXd scaled = m.bandwidth.cwiseInverse().asDiagonal() * m.positions;
    const Eigen::VectorXd inv_h = m.bandwidth.cwiseInverse();
    const double log_peak = m.log_peak();
    Eigen::VectorXd z(m.dim);
    return math::lowest_over_workspace(m.workspace, [&](const Eigen::VectorXd& q) {
      z = q.cwiseProduct(inv_h);
      double d2_min = std::numeric_limits<double>::infinity();
      for (Eigen::Index n = 0; n < scaled.cols(); ++n)
        d2_min = std::min(d2_min, (scaled.col(n) - z).squaredNorm());
      return log_peak - 0.5 * d2_min;
    });
  }

  void use(LwrModel m) override {
    model_ = std::move(m);
    regression_.emplace(*model_, config_.ridge);
    log_peak_ = model_->log_peak();
    x_.setZero(model_->dim);
    v_hat_.setZero(model_->dim);
    x_hat_.setZero(model_->dim);
  }

  LwrConfig config_;
  std::optional<LocalRegression> regression_;  ///< points into *model_
  double log_peak_ = 0.0;
  Eigen::VectorXd x_, v_hat_, x_hat_;
};

}  // namespace mimic::lwr

MIMIC_EXPORT_ENCODER(mimic::lwr::LwrEncoder, "lwr", "1.0.0",
                     "Locally weighted regression over every demonstrated sample, kernel width "
                     "fitted with Ceres (Atkeson et al. [25], Sec. III-B)",
                     mimic::sdk::params_toml(mimic::lwr::table()))
