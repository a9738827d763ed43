// The `lwpr` encoder plugin: Locally Weighted Projection Regression of ẋ on x (Vijayakumar,
// D'Souza & Schaal 2005), the LWPR baseline of Sec. III-B. Fitting runs `passes` shuffled passes
// of incremental learning (optionally moving w_gen until the field count matches a target, as
// the paper matched K); every step predicts ẋ̂ by LWPR and x̂, L(x) from the receptive fields
// (lwpr_targets.hpp).
#include <optional>

#include "core/common/error.hpp"
#include "core/math/likelihood_bounds.hpp"
#include "core/sdk/boundary.hpp"
#include "core/sdk/model_encoder.hpp"
#include "lwpr_config.hpp"
#include "lwpr_model.hpp"
#include "lwpr_targets.hpp"

namespace mimic::lwpr {

class LwprEncoder final : public sdk::ModelEncoder<LwprModel> {
 public:
  static constexpr mimic_capabilities kProvides =
      MIMIC_CAP_TARGET_POSITION | MIMIC_CAP_TARGET_VELOCITY | MIMIC_CAP_LOG_LIKELIHOOD;

  explicit LwprEncoder(const sdk::Config& c)
      : ModelEncoder(kModelFormat, kModelVersion), config_(parse_config(c)) {}

  void fit(const DemoSet& demos, const sdk::Host& host) override {
    const Eigen::MatrixXd X = demos.all_positions(), Y = demos.all_velocities();
    if (X.cols() < 2) throw Error("LWPR needs at least 2 samples", ErrorKind::argument);
    math::LwprOptions options = config_.options;
    math::set_lwpr_normalization_from_data(options, X, Y);  // inputs and outputs by range
    LwprModel m;
    m.dim = demos.dim();
    if (config_.num_receptive_fields > 0) {
      const int K = config_.num_receptive_fields;
      auto fit = math::fit_lwpr_with_field_count(
          X, Y, K, config_.passes, options, 16, [&](int done, int total, double w, int count) {
            host.progress(("w_gen search (" + std::to_string(count) +
                           " fields at w_gen = " + std::to_string(w) + ")")
                              .c_str(),
                          done, total, w);
          });
      m.lwpr = fit.model.data();
      m.w_gen = fit.w_gen;
      m.nmse = fit.report.nmse;
      const int got = math::lwpr_field_count(fit.model);
      // A field count that no w_gen in (0, w_prune) gives is not silently replaced by another.
      if (got == K)
        host.info("num_receptive_fields = " + std::to_string(K) + " matched");
      else
        host.warn("num_receptive_fields = " + std::to_string(K) +
                  " cannot be matched: no w_gen in (0, w_prune) gives it, kept the closest, " +
                  std::to_string(got) + " fields");
    } else {
      auto [model, report] = math::fit_lwpr(X, Y, config_.passes, options, [&](int pass, double e) {
        host.progress("pass", pass, config_.passes, e);
      });
      m.lwpr = model.data();
      m.w_gen = options.w_gen;
      m.nmse = report.nmse;
    }
    m.num_receptive_fields = math::lwpr_field_count(math::Lwpr(m.lwpr));
    m.workspace = sdk::workspace_box(config_.box, demos);
    FieldTargets targets(m.lwpr);
    m.log_likelihood_min = math::lowest_over_workspace(
        m.workspace, [&](const Eigen::VectorXd& q) { return targets.log_likelihood(q); });
    use(std::move(m));
  }

  mimic_status step(const mimic_state& now, double, mimic_target& out,
                    mimic_error* err) noexcept override {
    if (!model_) return sdk::fail(err, MIMIC_E_STATE, "lwpr", "step before fit or load");
    if (const auto s = sdk::read_position(now, out, model_->dim, x_, "lwpr", err); s != MIMIC_OK)
      return s;
    lwpr_->predict(x_, v_hat_, ws_);  // ẋ̂ = LWPR(x)
    const double L = targets_->evaluate(x_, x_hat_);
    if (!v_hat_.allFinite() || !x_hat_.allFinite())
      return sdk::fail(err, MIMIC_E_NUMERIC, "lwpr", "step: non-finite prediction");
    out.valid = 0;
    sdk::write_position_velocity(out, x_hat_, v_hat_);
    // L_max = 0: at a centre, w = 1.
    sdk::write_log_likelihood(out, L, std::min(model_->log_likelihood_min, -1.0), 0.0);
    return MIMIC_OK;
  }

  std::string inspect() const override {
    nlohmann::json j = model_to_json(model());
    // For plots: the fields' centres and metrics, without the learning statistics.
    nlohmann::json fields = nlohmann::json::array();
    for (std::size_t d = 0; d < model_->lwpr.outputs.size(); ++d)
      for (const auto& f : model_->lwpr.outputs[d].fields)
        fields.push_back({{"output", d + 1},
                          {"centre", sdk::to_json(Eigen::VectorXd(
                                         f.c.cwiseProduct(model_->lwpr.options.norm_in)))},
                          {"projections", f.num_projections()},
                          {"trustworthy", f.trustworthy}});
    j.erase("lwpr");
    j["receptive_fields"] = fields;
    j["gaussians"] = nlohmann::json::array();
    return j.dump(1);
  }

 private:
  nlohmann::json to_json(const LwprModel& m) const override { return model_to_json(m); }
  LwprModel from_json(const nlohmann::json& j) const override {
    LwprModel m = model_from_json(j);
    try {
      math::Lwpr check(m.lwpr);  // sizes, finiteness, options
    } catch (const Error& e) {
      throw Error(std::string("model: ") + e.what(), ErrorKind::io);
    }
    return m;
  }
  int num_components(const LwprModel& m) const override { return m.num_receptive_fields; }
  void use(LwprModel m) override {
    math::Lwpr lwpr(m.lwpr);  // built before anything is replaced
    FieldTargets targets(m.lwpr);
    math::LwprWorkspace ws = lwpr.make_workspace();
    lwpr_.emplace(std::move(lwpr));
    targets_.emplace(std::move(targets));
    ws_ = std::move(ws);
    x_.setZero(m.dim);
    v_hat_.setZero(m.dim);
    x_hat_.setZero(m.dim);
    model_ = std::move(m);
  }

  LwprConfig config_;
  std::optional<math::Lwpr> lwpr_;
  std::optional<FieldTargets> targets_;
  math::LwprWorkspace ws_;
  Eigen::VectorXd x_, v_hat_, x_hat_;
};

}  // namespace mimic::lwpr

MIMIC_EXPORT_ENCODER(mimic::lwpr::LwprEncoder, "lwpr", "1.0.0",
                     "Locally Weighted Projection Regression of xdot on x (Vijayakumar et al. "
                     "2005), x-hat from the receptive fields (Sec. III-B)",
                     mimic::sdk::params_toml(mimic::lwpr::table()))
