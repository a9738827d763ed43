// The learned model of the `tgmr` encoder: a GMM over ξ = [t; x; ẋ] (2D + 1 dimensions) fitted
// by EM on the DTW-aligned demonstrations (Sec. III-B), the duration of the reference, and the
// workspace W of Eq. (4). Saved as versioned JSON: {"format": "mimic.tgmr", "version": 2}.
#pragma once

#include <nlohmann/json.hpp>

#include "core/math/gmm.hpp"
#include "core/math/likelihood_bounds.hpp"
#include "core/sdk/encoder.hpp"
#include "core/signal/demonstration.hpp"
#include "tgmr_config.hpp"

namespace mimic::tgmr {

inline constexpr const char* kModelFormat = "mimic.tgmr";
inline constexpr int kModelVersion = 2;  ///< 2: the goal

struct TgmrModel {
  int dim = 0;            ///< D
  math::Gmm gmm;          ///< π_k, N(μ_k, Σ_k) over [t; x; ẋ], t in seconds from 0
  double duration = 0.0;  ///< of the reference demonstration (s)
  Eigen::VectorXd goal;   ///< D, the demonstrations' mean end point (after_end = "hold")
  math::Box workspace;    ///< W of Eq. (4)
  int reference = 0;      ///< the medoid demonstration (1-based in the file)
  int iterations = 0;     ///< EM iterations
  double log_likelihood = 0.0;
  int64_t num_samples = 0;

  int num_states() const { return static_cast<int>(gmm.components.size()); }
};

/// Aligns the demonstrations by DTW, pools [t - t_0; x; ẋ] and fits the GMM.
TgmrModel fit_model(const DemoSet& demos, const TgmrConfig& config, const sdk::Host& host);

nlohmann::json model_to_json(const TgmrModel& m);
/// Checks every member (sizes, finiteness, priors a distribution, SPD covariances).
TgmrModel model_from_json(const nlohmann::json& j);

}  // namespace mimic::tgmr
