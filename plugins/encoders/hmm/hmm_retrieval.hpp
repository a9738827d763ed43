// Reproduction with the `hmm` encoder: at every step, from the current state,
//   h      the forward variable of the HMM on the position marginal (Sec. II-A), or spatial
//   weights; ẋ̂      = Σ h_i [μ_i^ẋ + Σ_i^ẋx (Σ_i^x)⁻¹ (x - μ_i^x)]            Eq. (1), GMR of ẋ
//   given x; x̂      = Σ h_i [μ_i^x + Σ_i^xẋ (Σ_i^ẋ)⁻¹ (ẋ - μ_i^ẋ)]             Appendix A, GMR of x
//   given ẋ
//            (or Σ h_i μ_i^x);
//   L(x)   = max_i log N(x; μ_i^x, Σ_i^x), with L_min, L_max of Eq. (4).
// With convergence = "terminal" (issue 10), a terminal state i (one holding at least half a
// demonstration's end, end_occupancy_i · M >= 1/2) has its linear system anchored at the
// goal g, ẋ̂_i = A*_i (x - g) (core/math/terminal_dynamics.hpp), and its share of the position
// target is the point of that system with the velocity the target is read at,
// x̂_i = g + A*_i⁻¹ u (u = ẋ̂, ẋ or 0 for the three target readings). Where the weights sit on
// terminal states the goal is then an equilibrium with zero velocity and zero position error,
// whatever κP: ẋ̂(g) = 0 and x̂(g) = g. (The position covariance stays the GMR's.)
// The forward variable reads N(x)^β (forward_likelihood_scale), its spatial fallback too, and
// nothing outside the demonstrated region once the robot has been inside (observation_outside).
// Everything is precomputed at construction; step() does not allocate.
#pragma once

#include <cmath>
#include <complex>
#include <optional>
#include <vector>

#include "core/math/forward_variable.hpp"
#include "core/math/gmr.hpp"
#include "core/math/likelihood_bounds.hpp"
#include "core/math/terminal_dynamics.hpp"
#include "hmm_config.hpp"
#include "hmm_model.hpp"
#include "mimic/encoder.h"

namespace mimic::hmm {

/// The terminal states: those holding at least half a demonstration's end (with convergence
/// "terminal"), every state ("all_states"), or none ("none", "lyapunov").
std::vector<char> terminal_states(const HmmModel& model, const HmmConfig& config);

class Retrieval {
 public:
  Retrieval(const HmmModel& model, const HmmConfig& config);

  /// The Gaussians the reproduction uses: the model's, with terminal states rewritten so that
  /// GMR of ẋ given x is A*(x - g). The stability analysis reads these.
  const std::vector<math::Gaussian>& states() const { return states_; }
  /// Whether state i is terminal (always false with convergence = "none").
  bool terminal(int i) const { return terminal_[static_cast<std::size_t>(i)] != 0; }
  const std::vector<math::TerminalSystem>& terminal_systems() const { return terminal_systems_; }

  /// Restarts the forward variable (the next step is h_1 ∝ Π_i N(x_1)).
  void reset() noexcept;
  /// Real-time: no allocation, no lock, no I/O.
  /// dt: the time since the previous step (s), for the states' durations.
  mimic_status step(const mimic_state& now, double dt, mimic_target& out,
                    mimic_error* err) noexcept;

  /// Eq. (2) at x with spatial weights h_i ∝ π_i N(x; μ_i^x, Σ_i^x): the autonomous field the
  /// field plot draws (the forward variable depends on the path, so a field cannot show it).
  /// Allocates; not for the control loop.
  Eigen::VectorXd field_velocity(const Eigen::VectorXd& x) const;

  const math::LikelihoodBounds& bounds() const { return bounds_; }
  int fallbacks() const { return fallbacks_; }  ///< steps whose forward variable underflowed
  double forward_likelihood_scale() const { return forward_likelihood_scale_; }  ///< β

 private:
  void lyapunov_correction() noexcept;
  bool euler_stable(double dt) noexcept;

  int D_, K_;
  HmmConfig config_;
  std::vector<char> terminal_;                          ///< K
  std::vector<math::TerminalSystem> terminal_systems_;  ///< K, empty entries when not terminal
  std::vector<math::Gaussian> states_;                  ///< K, as used (see states())
  Eigen::VectorXd goal_;                                ///< g, D
  math::Gmr velocity_given_position_;                   ///< Eq. (1)
  math::Gmr position_given_velocity_;                   ///< Appendix A
  math::ForwardFilter filter_;
  math::LikelihoodBounds bounds_;
  Eigen::VectorXd log_pi_;   ///< log occupancy (or 0 when spatial_priors = false)
  Eigen::MatrixXd centres_;  ///< D x K, μ_i^x
  std::vector<Eigen::MatrixXd> position_covariances_;  ///< Σ_i^x
  // Real-time buffers, sized here.
  math::GmrWorkspace ws_v_, ws_x_;
  Eigen::VectorXd x_, v_, log_b_, log_b_scaled_, h_, x_hat_, v_hat_, u_;
  Eigen::MatrixXd cov_x_, cov_v_;
  int fallbacks_ = 0;
  double forward_likelihood_scale_ = 1.0;  ///< β, resolved
  double sample_period_ = 0.0;  ///< Δt_d with forward_time = "seconds", else 0 (per update)
  double lyapunov_rate_ = 0.0;  ///< c of convergence = "lyapunov" (1/s)
  /// observation_outside: the demonstrated region is L(x) >= demos_floor_, the lowest L(x_n) of
  /// the closest reading over the demonstrated positions (-inf: unknown, everywhere inside);
  /// joined_: the robot has been inside since the last reset.
  double demos_floor_ = -INFINITY;
  bool joined_ = false;
  /// The poles of every terminal state's A*, and the last step length checked against them.
  std::vector<std::complex<double>> terminal_poles_;
  double checked_dt_ = 0.0;
};

}  // namespace mimic::hmm
