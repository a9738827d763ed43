// Reproduction with the `hmm` encoder: at every step, from the current state,
//   h      the forward variable of the HMM on the position marginal (Sec. II-A), or spatial
//   weights; ẋ̂      = Σ h_i [μ_i^ẋ + Σ_i^ẋx (Σ_i^x)⁻¹ (x - μ_i^x)]            Eq. (1), GMR of ẋ
//   given x; x̂      = Σ h_i [μ_i^x + Σ_i^xẋ (Σ_i^ẋ)⁻¹ (ẋ - μ_i^ẋ)]             Appendix A, GMR of x
//   given ẋ
//            (or Σ h_i μ_i^x);
//   L(x)   = max_i log N(x; μ_i^x, Σ_i^x), with L_min, L_max of Eq. (4).
// Everything is precomputed at construction; step() does not allocate.
#pragma once

#include <optional>

#include "core/math/forward_variable.hpp"
#include "core/math/gmr.hpp"
#include "core/math/likelihood_bounds.hpp"
#include "hmm_config.hpp"
#include "hmm_model.hpp"
#include "mimic/encoder.h"

namespace mimic::hmm {

class Retrieval {
 public:
  Retrieval(const HmmModel& model, const HmmConfig& config);

  /// Restarts the forward variable (the next step is h_1 ∝ Π_i N(x_1)).
  void reset() noexcept;
  /// Real-time: no allocation, no lock, no I/O.
  mimic_status step(const mimic_state& now, mimic_target& out, mimic_error* err) noexcept;

  const math::LikelihoodBounds& bounds() const { return bounds_; }
  int fallbacks() const { return fallbacks_; }  ///< steps whose forward variable underflowed

 private:
  int D_, K_;
  HmmConfig config_;
  math::Gmr velocity_given_position_;  ///< Eq. (1)
  math::Gmr position_given_velocity_;  ///< Appendix A
  math::ForwardFilter filter_;
  math::LikelihoodBounds bounds_;
  Eigen::VectorXd log_pi_;   ///< log occupancy (or 0 when spatial_priors = false)
  Eigen::MatrixXd centres_;  ///< D x K, μ_i^x
  std::vector<Eigen::MatrixXd> position_covariances_;  ///< Σ_i^x
  // Real-time buffers, sized here.
  math::GmrWorkspace ws_v_, ws_x_;
  Eigen::VectorXd x_, v_, log_b_, h_, x_hat_, v_hat_;
  Eigen::MatrixXd cov_x_, cov_v_;
  int fallbacks_ = 0;
};

}  // namespace mimic::hmm
