// The `tgmr` encoder plugin: time-dependent Gaussian Mixture Regression, the first baseline
// of Sec. III-B (Calinon et al. [12]): demonstrations aligned by DTW, a GMM on [t, x, ẋ], and
// at every step x̂, ẋ̂ and their covariances by GMR given the time since reset.
#include <optional>

#include "core/common/error.hpp"
#include "core/sdk/model_encoder.hpp"
#include "tgmr_config.hpp"
#include "tgmr_model.hpp"
#include "tgmr_retrieval.hpp"

namespace mimic::tgmr {

class TgmrEncoder final : public sdk::ModelEncoder<TgmrModel> {
 public:
  static constexpr mimic_capabilities kProvides =
      MIMIC_CAP_TARGET_POSITION | MIMIC_CAP_TARGET_VELOCITY | MIMIC_CAP_POSITION_COVARIANCE |
      MIMIC_CAP_VELOCITY_COVARIANCE | MIMIC_CAP_LOG_LIKELIHOOD | MIMIC_CAP_WEIGHTS |
      MIMIC_CAP_PHASE;

  explicit TgmrEncoder(const sdk::Config& c)
      : ModelEncoder(kModelFormat, kModelVersion), config_(parse_config(c)) {}

  void fit(const DemoSet& demos, const sdk::Host& host) override {
    use(fit_model(demos, config_, host));
  }

  mimic_status step(const mimic_state& now, double dt, mimic_target& out,
                    mimic_error* err) noexcept override {
    if (!retrieval_) return sdk::fail(err, MIMIC_E_STATE, "tgmr", "step before fit or load");
    return retrieval_->step(now, dt, out, err);
  }

  std::string inspect() const override {
    nlohmann::json j = model_to_json(model());
    // The ABI's "gaussians" are over [x; ẋ]: the marginals of the GMM's components without t.
    const int d = 2 * model_->dim;
    nlohmann::json gaussians = nlohmann::json::array();
    for (int k = 0; k < model_->num_states(); ++k) {
      const auto& g = model_->gmm.components[static_cast<std::size_t>(k)];
      gaussians.push_back(
          {{"weight", model_->gmm.priors(k)},
           {"mean", sdk::to_json(Eigen::VectorXd(g.mean.tail(d)))},
           {"covariance", sdk::to_json(Eigen::MatrixXd(g.covariance.bottomRightCorner(d, d)))},
           {"time_mean", g.mean(0)},
           {"time_variance", g.covariance(0, 0)}});
    }
    j["time_gaussians"] = j["gaussians"];
    j["gaussians"] = gaussians;
    j["log_likelihood_min_table"] = {{"t", sdk::to_json(retrieval_->table_times())},
                                     {"min", sdk::to_json(retrieval_->table_likelihood_min())}};
    return j.dump(1);
  }

 private:
  nlohmann::json to_json(const TgmrModel& m) const override { return model_to_json(m); }
  TgmrModel from_json(const nlohmann::json& j) const override { return model_from_json(j); }
  int num_components(const TgmrModel& m) const override { return m.num_states(); }
  void use(TgmrModel m) override {
    Retrieval r(m, config_.hold_at_end,
                config_.terminal_rate);  // built before anything is replaced
    retrieval_.emplace(std::move(r));
    model_ = std::move(m);
  }
  void restart(double) override { retrieval_->reset(); }  // t = 0

  TgmrConfig config_;
  std::optional<Retrieval> retrieval_;
};

}  // namespace mimic::tgmr

MIMIC_EXPORT_ENCODER(mimic::tgmr::TgmrEncoder, "tgmr", "1.1.0",
                     "Time-dependent GMR: DTW-aligned demos, GMM on [t, x, xdot], GMR given t "
                     "(Calinon et al. [12], Sec. III-B)",
                     mimic::sdk::params_toml(mimic::tgmr::table()))
