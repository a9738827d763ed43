// The `hmm` encoder plugin: the paper's method (Sec. II). A continuous HMM over
// [x, ẋ] learned by Baum-Welch; reproduction through GMR weighted by the HMM's
// forward variable; L(x), L_min, L_max for the adaptive stiffness of Eq. (4).
#include <optional>
#include <sstream>

#include "core/common/error.hpp"
#include "core/sdk/model_encoder.hpp"
#include "hmm_config.hpp"
#include "hmm_fit.hpp"
#include "hmm_model.hpp"
#include "hmm_retrieval.hpp"
#include "hmm_state_space.hpp"

namespace mimic::hmm {

class HmmEncoder final : public sdk::ModelEncoder<HmmModel>,
                         public sdk::StateSpace,
                         public sdk::Score {
 public:
  static constexpr mimic_capabilities kProvides =
      MIMIC_CAP_TARGET_POSITION | MIMIC_CAP_TARGET_VELOCITY | MIMIC_CAP_POSITION_COVARIANCE |
      MIMIC_CAP_VELOCITY_COVARIANCE | MIMIC_CAP_LOG_LIKELIHOOD | MIMIC_CAP_WEIGHTS;

  explicit HmmEncoder(const sdk::Config& c)
      : ModelEncoder(kModelFormat, kModelVersion), config_(parse_config(c)) {}

  void fit(const DemoSet& demos, const sdk::Host& host) override {
    use(fit_model(demos, config_, host));
  }

  mimic_status step(const mimic_state& now, double dt, mimic_target& out,
                    mimic_error* err) noexcept override {
    if (!retrieval_) return sdk::fail(err, MIMIC_E_STATE, "hmm", "step before fit or load");
    return retrieval_->step(now, dt, out, err);
  }

  // mimic.encoder.state_space/1 and mimic.encoder.score/1 (hmm_state_space.hpp).
  int num_states() const override { return model().num_states(); }
  sdk::LinearState linear_state(int i) const override {
    return hmm::linear_state(model(), *retrieval_, config_, i);
  }
  Eigen::VectorXd field_velocity(const Eigen::VectorXd& x) const override {
    (void)model();  // throws before fit or load
    return retrieval_->field_velocity(x);
  }
  double score(const Demonstration& trajectory) const override {
    return trajectory_log_likelihood(model(), trajectory);
  }

  std::string inspect() const override {
    nlohmann::json j = model_to_json(model());
    nlohmann::json gaussians = nlohmann::json::array();
    // The Gaussians the reproduction uses: terminal states anchored at the goal (issue 10).
    for (int i = 0; i < model_->num_states(); ++i) {
      const auto& g = retrieval_->states()[static_cast<std::size_t>(i)];
      nlohmann::json state = {{"weight", model_->occupancy(i)},
                              {"mean", sdk::to_json(g.mean)},
                              {"covariance", sdk::to_json(g.covariance)},
                              {"terminal", retrieval_->terminal(i)}};
      if (retrieval_->terminal(i)) {
        const auto& t = retrieval_->terminal_systems()[static_cast<std::size_t>(i)];
        state["terminal_rate"] = t.rate;
        state["terminal_contraction"] = t.contraction;
      }
      gaussians.push_back(state);
    }
    j["gaussians"] = gaussians;
    j["goal"] = sdk::to_json(model_->goal);
    j["log_likelihood_min"] = retrieval_->bounds().min;
    j["log_likelihood_max"] = retrieval_->bounds().max;
    j["log_likelihood_min_exact"] = retrieval_->bounds().exact_min;
    return j.dump(1);
  }

 private:
  nlohmann::json to_json(const HmmModel& m) const override { return model_to_json(m); }
  HmmModel from_json(const nlohmann::json& j) const override { return model_from_json(j); }
  int num_components(const HmmModel& m) const override { return m.num_states(); }
  void use(HmmModel m) override {
    Retrieval r(m, config_);  // built before anything is replaced
    retrieval_.emplace(std::move(r));
    model_ = std::move(m);
  }
  void restart(double) override { retrieval_->reset(); }

  HmmConfig config_;
  std::optional<Retrieval> retrieval_;
};

}  // namespace mimic::hmm

MIMIC_EXPORT_ENCODER(
    mimic::hmm::HmmEncoder, "hmm", "1.2.0",
    "HMM over [x, xdot] + GMR with forward-variable weights (Calinon et al., Sec. II), ending at "
    "rest at the demonstrations' end",
    mimic::sdk::params_toml(mimic::hmm::table()))
