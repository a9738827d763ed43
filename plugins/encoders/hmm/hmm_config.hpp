// Parameters of the `hmm` encoder (`mimic describe hmm`), Sec. II of the paper.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/math/hmm.hpp"
#include "core/params/param_table.hpp"
#include "core/sdk/config.hpp"
#include "core/sdk/workspace_params.hpp"

namespace mimic::hmm {

enum class Weights { forward, spatial };  ///< Sec. II-A
/// x̂: GMR of x given the current ẋ (Appendix A as printed), given the desired ẋ̂, or Σ h_i μ_i^x.
enum class TargetPosition { gmr_on_velocity, gmr_on_desired_velocity, weighted_centers };
enum class Likelihood { closest, mixture };   ///< L(x) of Eq. (4)
enum class Workspace { demos, box };          ///< W of Eq. (4)
enum class LikelihoodMin { paper, closest };  ///< L_min of Eq. (4), see table()
/// How the reproduction ends (issue 10): as the paper has it (none); at the demonstrations' end
/// point, a stable equilibrium of the terminal states (terminal) or of every state (all_states:
/// SEDS's constraints, core/math/terminal_dynamics.hpp); or by an online correction of ẋ̂ that
/// makes ||x - g||² decrease (lyapunov: CLF-DM with a quadratic V).
enum class Convergence { none, terminal, all_states, lyapunov };

/// An expansion rate (per demonstration duration T) below which a pole counts as not expanding:
/// an error grows by at most e^0.01 = 1 % over a whole demonstration. Rounding leaves the poles
/// a state's data do not define (a noise-free segment spans a plane in D > 2) at ±1e-16..1e-3,
/// and an exact test against 0 would decide by their sign.
inline constexpr double kNegligibleExpansion = 0.01;
inline constexpr double kPerStateScale = -1.0;  ///< forward_likelihood_scale = "per_state"
inline constexpr int kAutoBicMax = -1;          ///< bic_range = "auto"

/// bic_range = "auto": the top of the range for demonstrations of mean_samples samples,
/// mean_samples / 25 within [8, 30].
int auto_bic_max(double mean_samples);

/// Every member is set from the configuration by the parameter table (table()), which holds
/// each parameter's one default.
struct HmmConfig {
  int num_states{};          ///< 0 = choose by BIC over bic_range
  int bic_min{}, bic_max{};  ///< bic_max = kAutoBicMax: bic_range = "auto", from the data
  math::HmmOptions em;       ///< init, topology, iterations, tolerance, seed, regularization
  Weights weights{};
  bool spatial_priors{};
  TargetPosition target_position{};
  Likelihood likelihood{};
  Workspace workspace{};
  LikelihoodMin likelihood_min{};
  Convergence convergence{};
  /// The terminal states contract at least at terminal_rate / (mean demonstration duration).
  double terminal_rate{};
  /// Each state's field may expand at most at max_state_expansion / (mean demonstration
  /// duration) about its centre (core/math/state_contraction.hpp); +inf: unbounded.
  double max_state_expansion{};
  /// What max_state_expansion bounds: A_i's symmetric part (contraction about the centre) or
  /// the real parts of A_i's poles (core/math/state_contraction.hpp).
  enum class StateBound { symmetric_part, poles, unstable } state_bound{};
  /// Each state's A_i: as EM fitted it, or refitted with a ridge chosen on held-out
  /// demonstrations (core/math/held_out_regression.hpp).
  enum class StateRegression { fitted, held_out } state_regression{};
  /// held_out: the most a refit may spread the state's velocities
  /// (core/math/held_out_regression.hpp).
  double max_velocity_spread{};
  /// β: the forward variable weighs the observations as N(x)^β against the transitions;
  /// kPerStateScale = (K / mean samples per demonstration) · min(1, 2 / D), resolved with the
  /// model.
  double forward_likelihood_scale{};
  /// The states' durations: geometric (a_ii alone, the paper), a_ii times the survival of the
  /// demonstrations' Gaussian duration (demonstrated), or that survival alone (semi_markov)
  /// (core/math/state_duration.hpp).
  enum class Duration { geometric, demonstrated, semi_markov } duration{};
  /// What one step of the forward variable (a_ij and the observation's β) is in time: the
  /// demonstrations' sample interval Δt_d (seconds: a control period Δt applies a_ii^(Δt / Δt_d)
  /// and N(x)^(β Δt / Δt_d)), or one update whatever Δt (update)
  /// (core/math/state_duration.hpp, self_transition_over).
  enum class ForwardTime { seconds, update } forward_time{};
  /// What the forward variable reads of a position outside the demonstrated region (less likely,
  /// for its closest state, than every demonstrated position): its likelihood, as everywhere
  /// (read, the paper); nothing, once the robot has been inside the region (ignored_once_joined:
  /// the transitions and durations alone move the state on); nothing, from the first step on
  /// (ignored).
  enum class ObservationOutside { read, ignored_once_joined, ignored } observation_outside{};
  sdk::WorkspaceParams box;  ///< the box W when workspace = box
};

/// The parameters of `hmm`: its schema (`mimic describe hmm`) and how each is read.
const ParamTable<HmmConfig>& table();

/// Reads and checks the configuration; errors name the key.
HmmConfig parse_config(const sdk::Config& c);

}  // namespace mimic::hmm
