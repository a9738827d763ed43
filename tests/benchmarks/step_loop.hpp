// One encoder step plus one adaptive PD step along a demonstration, through the loader and the
// ABI as the host runs them (M5): shared by the encoder benchmarks and the peer comparison.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>

#include "core/runtime/handles.hpp"
#include "core/runtime/plugin_registry.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic::bench {

inline const PluginRegistry& build_plugins() {
  static const PluginRegistry r({std::filesystem::path(MIMIC_BUILD_PLUGIN_DIR)});
  return r;
}

/// The encoder fitted on `demos`, stepped along demonstration 1 and restarted at its end
/// (time-driven encoders). weights: how many activation weights h_i to ask for (0: none).
class StepLoop {
 public:
  StepLoop(const char* encoder_id, const std::string& encoder_config,
           const std::string& controller_config, const DemoSet& demos, int weights)
      : encoder_(build_plugins().find(MIMIC_KIND_ENCODER, encoder_id), encoder_config),
        controller_(build_plugins().find(MIMIC_KIND_CONTROLLER, "adaptive_pd"), controller_config),
        demo_(demos.demos[0]),
        D_(demos.dim()),
        x_hat_(D_),
        v_hat_(D_),
        acc_(D_),
        h_(std::max(weights, 1)) {
    encoder_.fit(demos);
    encoder_.reset(demo_.position.col(0), Eigen::VectorXd(), kDt);
    controller_.set_time_scale(demos.mean_duration(), kDt);  // as the host does: kp_max = "auto"
    controller_.reset(D_, kDt);
    target_ =
        target_over(D_, x_hat_.data(), v_hat_.data(), weights > 0 ? h_.data() : nullptr, weights);
    command_ = {sizeof command_, D_, acc_.data(), 0, 0};
  }

  /// One encoder step and one controller step at the next sample.
  void step() {
    const mimic_state now{sizeof(mimic_state), D_, demo_.position.col(k_).data(),
                          demo_.velocity.col(k_).data(), 0.0};
    status_ |= encoder_.step(now, kDt, target_, err_);
    status_ |= controller_.step(now, target_, kDt, command_, err_);
    if (++k_ == demo_.length()) {
      k_ = 0;
      encoder_.reset(demo_.position.col(0), Eigen::VectorXd(), kDt);
    }
  }

  /// "" when every step succeeded with a desired velocity and a finite command, else why not.
  std::string failure() const {
    if (status_ != MIMIC_OK) return err_.message;
    if (!(target_.valid & MIMIC_TARGET_VELOCITY) || !acc_.allFinite())
      return "the steps gave no desired velocity or a non-finite acceleration";
    return "";
  }
  const double* command() const { return acc_.data(); }

 private:
  static constexpr double kDt = 0.003;
  EncoderHandle encoder_;
  ControllerHandle controller_;
  Demonstration demo_;
  int D_;
  Eigen::VectorXd x_hat_, v_hat_, acc_, h_;
  mimic_target target_{};
  mimic_command command_{};
  mimic_error err_{};
  Eigen::Index k_ = 0;
  mimic_status status_ = MIMIC_OK;
};

}  // namespace mimic::bench
