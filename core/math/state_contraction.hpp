// Per-state contraction (issue 10, item 4): each state's linear system of Eq. (2),
// ẋ = μ^ẋ + A_i (x - μ^x) with A_i = Σ^ẋx (Σ^x)⁻¹ (GMR of ẋ given x within one state), is
// bounded in how fast it may push the robot away from the state's centre.
//
// A small ridge keeps A_i's poles (the rotational, contracting fields of the paper's figures),
// but where a state's data say little, A_i's symmetric part S = (A_i + A_iᵀ)/2 may have large
// positive eigenvalues (directions in which the field expands): from a start a little off the
// demonstrations the robot then runs away along them, and the position target of GMR follows it.
// The bound: every eigenvalue of S above `max_expansion` (1/s) is lowered to it,
//
//   A_i ← A_i - V (Λ - min(Λ, max_expansion)) Vᵀ,   S = V Λ Vᵀ,
//
// which leaves A_i's rotation (its antisymmetric part) and its contracting directions as they
// were, and makes ||x - μ^x||² grow at most at 2 max_expansion under ẋ = μ^ẋ + A_i (x - μ^x).
// This is SEDS's condition (Khansari-Zadeh & Billard 2011) relaxed to a bound per state, about
// the state's own centre instead of the goal, so the states keep their own velocities.
//
// The state's Gaussian is rewritten so that GMR of ẋ given x returns the bounded system, with
// its position marginal (the weights h_i and L(x)) and its conditional covariance Σ^ẋ|x kept:
//
//   Σ^ẋx ← A_i Σ^x,   Σ^ẋ ← A_i Σ^x A_iᵀ + Σ^ẋ|x   (μ^ẋ unchanged).
#pragma once

#include "core/math/gaussian.hpp"

namespace mimic::math {

struct StateContraction {
  Gaussian gaussian;             ///< the state, its GMR bounded
  double largest_expansion = 0;  ///< λ_max(S), or the largest Re λ(A_i), before the bound (1/s)
  bool bounded = false;          ///< the bound changed A_i
};

/// The state with its GMR of ẋ given x replaced by ẋ = μ^ẋ + A (x - μ^x): Σ^ẋx ← A Σ^x,
/// Σ^ẋ ← A Σ^x Aᵀ + Σ^ẋ|x, the rest kept. Throws as bound_state_expansion, and (argument) for
/// an A that is not a finite D x D matrix.
Gaussian with_regression(const Gaussian& state, const Eigen::MatrixXd& A);

/// state: a Gaussian over [x; ẋ] (2D). Throws mimic::Error (argument) on sizes or a NaN
/// bound, (numeric) if Σ^x is not positive definite or the moments are not finite.
StateContraction bound_state_expansion(const Gaussian& state, double max_expansion);

/// The weaker bound on A_i's poles instead of its symmetric part: every eigenvalue of A_i whose
/// real part exceeds `max_real_part` (1/s) is moved left to it, through the real Schur form
/// A_i = U T Uᵀ (each 1 x 1 block of T, or both diagonal entries of a 2 x 2 block holding a
/// complex pair, lowered by the excess), so every other pole and the invariant subspaces that
/// lead the Schur order are kept. The state's own system ẋ = μ^ẋ + A_i (x - μ^x) is then stable
/// about its equilibrium (for max_real_part < 0), but, unlike under bound_state_expansion, ||x -
/// μ^x|| may grow for a while where A_i is far from normal. Same errors as bound_state_expansion.
StateContraction bound_state_poles(const Gaussian& state, double max_real_part);

}  // namespace mimic::math
