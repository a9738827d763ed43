// The `dmp` encoder plugin: Dynamic Movement Primitives as reformulated in the paper's
// Appendix B, Eq. (5): ẍ = (x̂ - x) κP - ẋ κV with the attractor x̂ = Σ h_i(s) μ_i^x moving
// along the canonical system. The step gives x̂ and ẋ̂ = 0, so the adaptive PD controller with
// fixed gains κV and κP = κV²/4 (gain = "fixed") computes exactly Eq. (5). No log-likelihood:
// the paper's DMP uses fixed gains.
#include <optional>

#include "core/common/error.hpp"
#include "core/sdk/boundary.hpp"
#include "core/sdk/model_encoder.hpp"
#include "dmp_config.hpp"
#include "dmp_model.hpp"

namespace mimic::dmp {

class DmpEncoder final : public sdk::ModelEncoder<DmpModel> {
 public:
  static constexpr mimic_capabilities kProvides =
      MIMIC_CAP_TARGET_POSITION | MIMIC_CAP_TARGET_VELOCITY | MIMIC_CAP_WEIGHTS | MIMIC_CAP_PHASE;

  explicit DmpEncoder(const sdk::Config& c)
      : ModelEncoder(kModelFormat, kModelVersion), config_(parse_config(c)) {}

  void fit(const DemoSet& demos, const sdk::Host& host) override {
    use(fit_model(demos, config_, host));
  }

  mimic_status step(const mimic_state& now, double dt, mimic_target& out,
                    mimic_error* err) noexcept override {
    if (!model_) return sdk::fail(err, MIMIC_E_STATE, "dmp", "step before fit or load");
    if (now.dim != model_->dim || out.dim != model_->dim)
      return sdk::fail(err, MIMIC_E_ARGUMENT, "dmp",
                       "step: state dimension differs from the model's D");
    model_->phase.weights(tau_, h_);
    x_hat_.noalias() = model_->centers * h_;  // x̂ = Σ h_i(s) μ_i^x, Eq. (5)
    if (!x_hat_.allFinite())
      return sdk::fail(err, MIMIC_E_NUMERIC, "dmp", "step: non-finite attractor");
    out.valid = 0;
    sdk::write_position_velocity(out, x_hat_, zero_);  // ẋ̂ = 0: the -ẋ κV term of Eq. (5)
    sdk::write_weights(out, h_);
    tau_ += dt;  // the canonical system's clock
    return MIMIC_OK;
  }

  std::string inspect() const override {
    nlohmann::json j = model_to_json(model());
    j["gaussians"] = nlohmann::json::array();  // no Gaussians over [x; ẋ]
    return j.dump(1);
  }

 private:
  nlohmann::json to_json(const DmpModel& m) const override { return model_to_json(m); }
  DmpModel from_json(const nlohmann::json& j) const override { return model_from_json(j); }
  int num_components(const DmpModel& m) const override { return m.num_basis(); }
  void restart(double) override { tau_ = 0.0; }  // s = 1 (discrete), θ = 0 (periodic)
  void use(DmpModel m) override {
    h_.setZero(m.num_basis());
    x_hat_.setZero(m.dim);
    zero_.setZero(m.dim);
    model_ = std::move(m);
  }

  DmpConfig config_;
  Eigen::VectorXd h_, x_hat_, zero_;  ///< real-time buffers, sized when the model is set
  double tau_ = 0.0;                  ///< time since reset (s)
};

}  // namespace mimic::dmp

MIMIC_EXPORT_ENCODER(mimic::dmp::DmpEncoder, "dmp", "1.0.0",
                     "Dynamic Movement Primitives, discrete and periodic (Appendix B, Eq. 5), "
                     "centres by least squares with Ceres",
                     mimic::sdk::params_toml(mimic::dmp::table()))
