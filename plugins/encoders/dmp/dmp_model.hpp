// The learned model of the `dmp` encoder: the canonical system and kernels (Phase), the gains,
// and the attractor centres Φ = (μ_1^x, ..., μ_K^x) of Eq. (5). Saved as versioned JSON:
// {"format": "mimic.dmp", "version": 1}.
#pragma once

#include <nlohmann/json.hpp>

#include "core/sdk/encoder.hpp"
#include "core/signal/demonstration.hpp"
#include "dmp_config.hpp"
#include "dmp_phase.hpp"

namespace mimic::dmp {

inline constexpr const char* kModelFormat = "mimic.dmp";
inline constexpr int kModelVersion = 1;

struct DmpModel {
  int dim = 0;
  Phase phase;
  double kv = 25.0;           ///< κV of Eq. (5)
  double kp = 156.25;         ///< κP = κV² / 4
  Eigen::MatrixXd centers;    ///< D x K, μ_i^x
  double residual_rms = 0;    ///< of the least squares over the attractors x̂_n
  int solver_iterations = 0;  ///< Ceres
  int64_t num_samples = 0;

  int num_basis() const { return static_cast<int>(centers.cols()); }
};

/// Appendix B: attractors x̂_n = ẍ_n/κP + ẋ_n κV/κP + x_n for every training sample, kernel
/// weights H from the canonical system, and Φ = argmin ||H Φ - X̂||² (+ ridge) with Ceres.
DmpModel fit_model(const DemoSet& demos, const DmpConfig& config, const sdk::Host& host);

nlohmann::json model_to_json(const DmpModel& m);
DmpModel model_from_json(const nlohmann::json& j);

}  // namespace mimic::dmp
