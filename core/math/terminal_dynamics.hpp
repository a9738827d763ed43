// The end of the demonstrations as a stable equilibrium (issue 10). The paper's discussion
// (Sec. VII) names the gap: "In DMP, the weights are determined through a decay term, which
// allows the system to guarantee convergence to the last attractor. In contrast, the HMM
// method has the disadvantage that its stability lies on proper choice of the gains". Left as
// it is, the last state's linear system of Eq. (2), ẋ = A x + b, has its equilibrium wherever
// the ridge and the state's mean velocity put it, so the robot passes the goal and settles
// where that drift and the position pull cancel.
//
// A *terminal* state (one in which demonstrations end) gets the linear system with its
// equilibrium at the goal g (the demonstrations' mean end point):
//
//   ẋ = A* (x - g),   A* = (C_ẋx - ρ r I)(C_xx + ρ I)⁻¹,
//
// the state's least-squares regression of ẋ on x - g through the origin, from its Gaussian's
// moments alone (the γ-weighted moments Baum-Welch fitted):
//
//   C_xx = E_i[(x-g)(x-g)ᵀ] = Σ^x + (μ^x - g)(μ^x - g)ᵀ,   C_ẋx = E_i[ẋ (x-g)ᵀ] = Σ^ẋx + μ^ẋ (μ^x -
//   g)ᵀ,
//
// shrunk towards the isotropic contraction -r I at the state's own rate
// r = sqrt(tr E_i[ẋẋᵀ] / tr C_xx) (speed over distance to the goal, 1/s): where the data say
// nothing (across a final approach that all demonstrations make along one line) the state
// contracts at the rate it approaches. ρ = ridge · tr(C_xx) / D.
//
// Stability (SEDS's condition, Khansari-Zadeh & Billard 2011, on the terminal states only):
// with the guaranteed contraction c_min = max(rate_fraction · r, min_contraction), if the
// symmetric part S = (A* + A*ᵀ)/2 has an eigenvalue above -c_min, then A* ← A* - c I with
// c = λ_max(S) + c_min, which keeps A*'s rotation and makes V = ||x - g||² decrease at least at
// the rate 2 c_min under ẋ = A*(x - g). min_contraction ties the approach to the
// demonstrations' own time scale where their last state says little about it (they may end
// still moving, as the pbdlib letters do).
// Any convex combination of such systems (the GMR weights h_i over several terminal states)
// shares that V, so the goal is asymptotically stable while the weights stay on them.
//
// The state's Gaussian is then rewritten so that GMR of ẋ given x (Eq. 1) returns exactly
// A*(x - g), keeping its position marginal (so the weights h_i and L(x) are unchanged) and its
// conditional covariance Σ^ẋ|x:
//
//   μ^ẋ ← A*(μ^x - g),   Σ^ẋx ← A* Σ^x,   Σ^ẋ ← A* Σ^x A*ᵀ + Σ^ẋ|x.
#pragma once

#include <Eigen/Core>

#include "core/math/gaussian.hpp"

namespace mimic::math {

struct TerminalOptions {
  double ridge = 0.1;            ///< ρ = ridge · tr(C_xx) / D, towards -r I
  double rate_fraction = 0.2;    ///< the guaranteed contraction rate, as a fraction of r
  double min_contraction = 0.0;  ///< a floor on the guaranteed contraction rate (1/s), and on r
};

struct TerminalSystem {
  Eigen::MatrixXd A;          ///< D x D, A*, symmetric part negative definite
  Eigen::MatrixXd A_inverse;  ///< D x D, (A*)⁻¹: the position where A*(x - g) = u is g + A*⁻¹ u
  double rate = 0.0;          ///< r, the state's own approach rate (1/s)
  double contraction = 0.0;  ///< -λ_max of A*'s symmetric part (> 0): V decays at >= 2x this
  Gaussian gaussian;         ///< the state's Gaussian rewritten so that GMR(ẋ | x) = A*(x - g)
};

/// state: a Gaussian over [x; ẋ] (2D); goal: D. Throws mimic::Error (argument) on sizes,
/// (numeric) if the moments are not finite or the state has neither spread nor speed.
TerminalSystem terminal_system(const Gaussian& state, const Eigen::VectorXd& goal,
                               const TerminalOptions& options = {});

}  // namespace mimic::math
