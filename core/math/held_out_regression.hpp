// Each state's linear system of Eq. (2) with its ridge chosen on held-out demonstrations
// (issue 10, item 4).
//
// GMR within state i gives ẋ = μ_i^ẋ + A_i (x - μ_i^x) with A_i = Σ_i^ẋx (Σ_i^x)⁻¹: the
// state's weighted least-squares regression of ẋ on x. A ridge on Σ_i^x keeps A_i from
// diverging where the state's data say little, but no fixed ridge fits every dataset:
//  - on noise-free data a state's samples lie on a thin stretch of path (in 2-D VITE data its
//    narrow direction has 10⁻⁵-10⁻⁷ of the variance of its long one), yet they define A_i
//    exactly there: within one VITE segment x - X = a e^{p1 t} + b e^{p2 t}, so A_i = p1 on a
//    and p2 on b fits every sample, with p1,2 the generator's poles. Any ridge above the
//    narrow variance flattens those poles towards 0;
//  - on demonstrations that differ (noise, other targets) the same narrow direction holds what
//    differs between them, a regression there fits one demonstration's quirks, and a state
//    whose A_i is fitted to them can carry a reproduction away (7-D VITE data: 38 times the
//    spread with a ridge of 10⁻⁶).
// What tells the two apart is whether A_i predicts a demonstration it was not fitted on. So for
// each state and each ridge ρ of a grid, relative to the ridge R EM applied to the state's Σ^x
// (its variances over those of its γ-weighted samples, per dimension), A_i(ρ) =
// C_ẋx (C_xx + ρ R)⁻¹ is fitted on the γ-weighted samples of all demonstrations but one and
// scored by its γ-weighted squared error on the one left out, summed over the demonstrations.
// From the largest ρ down, the first whose error is within (1 + tolerance) of the least (or at
// the level of rounding) is kept, and A_i is refitted with it on all of them; a refit whose
// poles are faster than max_rate or right of max_real_part, or whose velocity spread over EM's
// position marginal, tr(A_i Σ^x A_iᵀ), exceeds max_velocity_spread² times the state's own, is
// passed over for the next smaller ρ. On identical (noise-free) demonstrations every held-out
// error equals the in-sample one, so a small ridge is kept and the poles are the data's own;
// on demonstrations that differ the held-out error grows where A_i fits quirks. (Identical
// copies of one noisy demonstration look noise-free to this test.)
//
// The state's Gaussian is rewritten as state_contraction.hpp does: Σ^ẋx ← A_i Σ^x and
// Σ^ẋ ← A_i Σ^x A_iᵀ + Σ^ẋ|x, its position marginal (and so the forward variable and L(x)) and
// its conditional covariance kept. A state that fewer than two demonstrations visit (a γ mass
// of at least min_mass each) keeps the Gaussian EM gave it.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "core/math/gaussian.hpp"

namespace mimic::math {

struct HeldOutRegressionOptions {
  /// The candidate ridges, relative to the ridge EM applied to Σ^x (each >= 0).
  std::vector<double> ridges = {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
  /// The largest ridge whose held-out error is within (1 + tolerance) of the least is kept.
  double tolerance = 0.1;
  /// A demonstration counts for a state if its γ mass there is at least this (samples).
  double min_mass = 1.0;
  /// A candidate whose A_i has a pole of modulus above this (1/s) is not taken: a rate the
  /// samples cannot resolve (set it to a fraction of 1/Δt). The first sample of a motion that
  /// starts at rest, for one, gives a pole of 1/Δt: its velocity jumps while its position has
  /// hardly moved.
  double max_rate = INFINITY;
  /// Nor is a candidate with a pole whose real part exceeds this (1/s): the refit only ever
  /// gives a state a system that is stable about its centre (hmm passes max_state_expansion /
  /// T), where it would otherwise need the bound of state_contraction.hpp.
  double max_real_part = INFINITY;
  /// Nor is one that would spread the state's velocities, over EM's position marginal, more
  /// than this many times its samples' own (in standard deviation): where EM's ridge widened
  /// Σ^x across a thin stretch of path, a steep A_i there would claim velocities the
  /// demonstrations never had (Σ^ẋ ← A_i Σ^x A_iᵀ + Σ^ẋ|x).
  double max_velocity_spread = 15.0;
};

struct HeldOutRegression {
  Gaussian state;      ///< the state, its GMR of ẋ given x the chosen regression
  double ridge = 0.0;  ///< the chosen relative ridge (NaN: kept as fitted)
  bool refitted = false;
};

/// states: K Gaussians over [x; ẋ] (2D); sequences: each 2D x T_m, [x; ẋ] per sample;
/// gammas: each K x T_m, the states' posterior per sample. Throws mimic::Error (argument) on
/// sizes or options, (numeric) if a state's Σ^x is not positive definite.
std::vector<HeldOutRegression> held_out_regressions(const std::vector<Gaussian>& states,
                                                    const std::vector<Eigen::MatrixXd>& sequences,
                                                    const std::vector<Eigen::MatrixXd>& gammas,
                                                    const HeldOutRegressionOptions& options = {});

}  // namespace mimic::math
