// The `hmm` model as the host analyses it (extension mimic.encoder.state_space/1): each
// state's linear system ẋ = A_i x + b_i of Eq. (2), read from the Gaussian the reproduction
// uses, and the affine position target x̂ = P x + Q ẋ + r that the configured
// target_position gives for that state alone (h_i = 1):
//   gmr_on_velocity (Appendix A):  P = 0,      Q = M',  r = v'
//   gmr_on_desired_velocity:       P = M' A,   Q = 0,   r = M' b + v'
//   weighted_centers:              P = 0,      Q = 0,   r = μ^x
// with M' = Σ^xẋ (Σ^ẋ)⁻¹, v' = μ^x - M' μ^ẋ (GMR of x given ẋ). A terminal state (anchored at
// the goal g, convergence = "terminal") reads x̂ = g + A*⁻¹ u, u the velocity the target is
// read at: Q = A*⁻¹, r = g for gmr_on_velocity; x̂ = x (P = I) for gmr_on_desired_velocity,
// since there u = A*(x - g); r = g for weighted_centers. convergence = "lyapunov" corrects ẋ̂
// at run time and is not part of these per-state systems.
// The score of a trajectory (mimic.encoder.score/1) is log p(O | λ) of the learned HMM over
// O = [x; ẋ] by the forward algorithm (Rabiner 1989, Eq. 21), without the duration model.
#pragma once

#include "core/sdk/encoder_extensions.hpp"
#include "hmm_config.hpp"
#include "hmm_model.hpp"
#include "hmm_retrieval.hpp"

namespace mimic::hmm {

sdk::LinearState linear_state(const HmmModel& model, const Retrieval& retrieval,
                              const HmmConfig& config, int index);

/// log p(O | λ) of one trajectory of the model's dimension.
double trajectory_log_likelihood(const HmmModel& model, const Demonstration& trajectory);

}  // namespace mimic::hmm
