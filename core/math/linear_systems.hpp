// Stability analysis of the mixture of linear systems (Sec. II-A, Fig. 1-2, Appendix A;
// algorithm notes Sec. 5). Each state is a Gaussian over ξ = [x; ẋ] (2D dimensions, x first).
//
// Basic model, Eq. (2): ẋ = A x + b, A = Σ^ẋx (Σ^x)⁻¹, b = μ^ẋ - A μ^x; poles = eig(A),
// equilibrium x* = -A⁻¹ b (the circles of Fig. 1).
//
// Extended model, Eq. (3) with Appendix A: substituting ẋ̂ = A x + b (GMR of velocity given
// position) and x̂ = M' ẋ + v' (GMR of position given velocity, M' = Σ^xẋ (Σ^ẋ)⁻¹,
// v' = μ^x - M' μ^ẋ) into ẍ = (ẋ̂ - ẋ) κV + (x̂ - x) κP gives
//   ẍ = C ẋ + C' x + C'',  C = κP M' - κV I,  C' = κV A - κP I,  C'' = κV b + κP v',
// i.e. d/dt [x; ẋ] = [[0, I], [C', C]] [x; ẋ] + [0; C''] — 2D poles per state ("four poles per
// Gaussian" for D = 2, Fig. 2). The paper's Appendix A prints M_i / C_i with garbled indices;
// this is the reading of the algorithm notes, checked against a numerical Jacobian in tests.
//
// Discrete time: the reproduction integrates with semi-implicit Euler (footnote 4, notes
// Sec. 4), v ← v + ẍ Δt then x ← x + v Δt. Substituting ẍ:
//   v' = C' Δt x + (I + Δt C) v + Δt C''
//   x' = (I + Δt² C') x + Δt (I + Δt C) v + Δt² C''
// so [x'; v'] = Φ [x; v] + φ with Φ = [[I + Δt² C', Δt (I + Δt C)], [Δt C', I + Δt C]],
// φ = [Δt² C''; Δt C'']. With κP = 0, κV = 1/Δt, I + Δt C = 0 and Φ = [[I + Δt A, 0], [A, 0]]:
// the basic model's Euler step x ← x + Δt (A x + b) (footnote 5), eigenvalues
// 1 + Δt eig(A) plus D zeros.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/math/gaussian.hpp"

namespace mimic::math {

/// A state's Gaussians below have mean 2D and covariance 2D x 2D; D is the position dimension.
struct BasicSystem {
  Eigen::MatrixXd A;                           ///< D x D
  Eigen::VectorXd b;                           ///< D
  Eigen::VectorXcd poles;                      ///< D, eig(A)
  std::optional<Eigen::VectorXd> equilibrium;  ///< -A⁻¹ b when A is well-conditioned
};

struct ExtendedSystem {
  Eigen::MatrixXd state_matrix;       ///< 2D x 2D: [[0, I], [C', C]] acting on [x; ẋ]
  Eigen::VectorXd offset;             ///< 2D: [0; C'']
  Eigen::VectorXcd poles_continuous;  ///< 2D, eig(state_matrix)
  Eigen::VectorXcd poles_discrete;    ///< 2D, eig(discrete_matrix)
  Eigen::MatrixXd discrete_matrix;    ///< 2D x 2D: Φ, the semi-implicit Euler map on [x; ẋ]
  Eigen::VectorXd discrete_offset;    ///< 2D: φ
};

/// A is "well-conditioned" for the equilibrium when σ_min(A) / σ_max(A) exceeds this.
inline constexpr double kEquilibriumMinRcond = 1e-10;

/// Eq. (2) for one state. g: mean 2D, covariance 2D x 2D. Throws mimic::Error (argument) if
/// the sizes are not 2D, (numeric) if Σ^x is not positive definite.
BasicSystem basic_system(const Gaussian& g, int D);

/// Appendix A for one state with gains kp (κP), kv (κV) and step dt (> 0). Throws like
/// basic_system, and also if Σ^ẋ is not positive definite or dt <= 0.
ExtendedSystem extended_system(const Gaussian& g, int D, double kp, double kv, double dt);

/// One system per state.
std::vector<BasicSystem> basic_systems(const std::vector<Gaussian>& states, int D);
std::vector<ExtendedSystem> extended_systems(const std::vector<Gaussian>& states, int D, double kp,
                                             double kv, double dt);

/// All real parts < 0 (footnote 2: asymptotic stability of ṡ = M s).
bool is_stable_continuous(const Eigen::VectorXcd& poles) noexcept;
/// All moduli < 1 (stability of s_{k+1} = Φ s_k).
bool is_stable_discrete(const Eigen::VectorXcd& poles) noexcept;

}  // namespace mimic::math
