// How long the demonstrations stayed in each state, and the time pressure that follows from it
// in the reproduction (issue 10: no stall at stroke reversals).
//
// An HMM's self-transition a_ii gives a geometric duration: the chance of leaving a state is
// the same after one step as after a thousand. Where the robot slows down inside a state (a
// stroke that turns back on itself, a spurious equilibrium of the state's linear system), the
// position evidence for staying outweighs that constant leak for ever, and the reproduction
// stalls. Explicit-duration HMMs (hidden semi-Markov models; Yu, "Hidden semi-Markov models",
// Artificial Intelligence 174, 2010; used for reproduction by Calinon et al., "Encoding the time
// and space constraints of a task in explicit-duration hidden Markov model", IROS 2011) let the
// chance of leaving grow with the time spent in the state.
//
// mimic keeps the paper's transitions and adds a Gaussian duration N(μ_i, σ_i²) per state
// (seconds, from the state occupancies of the demonstrations): with τ_i the expected time the
// robot has spent in state i, the probability of staying over a step of Δt is
//
//   stay_i = a_ii · exp(-η_i(τ_i) Δt),   η(τ) = φ(z) / (σ Q(z)),  z = (τ - μ) / σ,
//
// η the hazard rate of the Gaussian duration (φ its density, Q its upper tail): about zero while
// τ is well below μ (the paper's forward variable), then growing without bound (η ≈ z / σ) once the
// state has lasted longer than the demonstrations stayed in it. The mass that leaves is shared
// among the other states in proportion to a_ij. The dwell times follow the mass: mass that stays
// ages by Δt, mass that arrives starts at Δt (the expected-duration approximation of the HSMM
// forward variable, which keeps each step O(K²) and allocation-free).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mimic::math {

struct StateDurations {
  Eigen::VectorXd mean;    ///< K, μ_i (s)
  Eigen::VectorXd stddev;  ///< K, σ_i (s), > 0
};

/// What the chance of staying in a state over a step is made of.
enum class SelfTransition {
  /// stay_i = a_ii exp(-η_i(τ_i) Δt): the paper's transitions times the duration's survival.
  /// a_ii leaks mass into the next state from the first step (a geometric duration whose spread
  /// equals its mean), so the weights of a left-right model smear over the states ahead of the
  /// robot and GMR blends their velocities: the reproduction cuts the motion's corners.
  kept,
  /// stay_i = exp(-η_i(τ_i) Δt): the Gaussian duration alone replaces a_ii, as an explicit-duration
  /// HMM sets its self-transitions to zero (Yu 2010, Sec. 2); a state is left mostly within
  /// μ_i ± 2σ_i of its entry and the exits keep the paper's a_ij / (1 - a_ii).
  replaced,
};

/// The spread floor of state durations estimated from few demonstrations: σ_i >= this · μ_i.
inline constexpr double kMinDurationSpread = 0.25;

/// μ_i and σ_i over the demonstrations: per_demo_seconds[m](i) is Σ_t γ_t(i) Δt of
/// demonstration m. σ_i is the spread over demonstrations, at least kMinDurationSpread · μ_i
/// (and > 0). Throws mimic::Error (argument) on an empty or ragged input.
StateDurations state_durations(const std::vector<Eigen::VectorXd>& per_demo_seconds);

/// The hazard rate η(τ) (1/s) of N(mean, stddev²) at τ. Real-time safe; finite for finite
/// inputs with stddev > 0.
double gaussian_hazard(double tau, double mean, double stddev) noexcept;

/// What a_ii stands for in time. An HMM's a_ij are per sample of the data it was fitted on;
/// a control loop whose period Δt differs from the demonstrations' sample interval Δt_d would,
/// applying a_ij once per update, move the forward variable Δt_d / Δt times faster or slower
/// than the demonstrations did. With sample_period = Δt_d > 0 the chain is read in seconds, as
/// the continuous-time chain with the same holding rate -ln(a_ii) / Δt_d and the same exits
/// e_ij = a_ij / (1 - a_ii): over Δt the chance of staying is
///
///   a_ii^(Δt / Δt_d)   (at most one jump per update; exact for Δt <= Δt_d up to O((Δt/Δt_d)²)),
///
/// which is a_ii itself when Δt = Δt_d (the paper's chain) and 1 when no time has passed.
/// sample_period = 0: a_ii once per update, whatever Δt.
double self_transition_over(double a_ii, double dt, double sample_period) noexcept;

/// The transition matrix of one step of dt seconds given the dwell times tau (K):
/// out(i, i) = s_ii exp(-η_i(τ_i) dt) with s_ii = self_transition_over(a_ii, dt, sample_period)
/// (1 with SelfTransition::replaced), out(i, j) = (1 - out(i, i)) a_ij / (1 - a_ii) for j != i
/// (a state without exits, a_ii = 1, keeps out(i, i) = 1). transition, out: K x K. Real-time
/// safe (out must be K x K already).
void duration_transition(const Eigen::Ref<const Eigen::MatrixXd>& transition,
                         const StateDurations& durations,
                         const Eigen::Ref<const Eigen::VectorXd>& tau, double dt,
                         Eigen::Ref<Eigen::MatrixXd> out,
                         SelfTransition self = SelfTransition::kept,
                         double sample_period = 0.0) noexcept;

/// The dwell times after the prediction step with `step_transition` from weights h (K):
/// τ_j ← (h_j s_jj (τ_j + dt) + (p_j - h_j s_jj) dt) / p_j, p_j = Σ_i h_i s_ij, where s is
/// step_transition; states that receive no mass restart at 0. Real-time safe.
void advance_dwell_times(const Eigen::Ref<const Eigen::VectorXd>& h,
                         const Eigen::Ref<const Eigen::MatrixXd>& step_transition, double dt,
                         Eigen::Ref<Eigen::VectorXd> tau) noexcept;

/// From this many states on, a prediction's K x K product (forward_predict, DurationPrediction)
/// goes through Eigen's GEMV; below, plain loops: the dispatch costs more than K² multiply-adds.
inline constexpr Eigen::Index kProductFromStates = 8;

/// The forward variable's prediction with explicit durations, as the control loop runs it:
/// the same as duration_transition followed by advance_dwell_times and Σ_i h_i s_ij (the
/// reference, which the tests compare it with), without forming the K x K matrix s. With the
/// exit distribution e_ij = a_ij / (1 - a_ii) precomputed,
///   p_j = h_j stay_j + Σ_i h_i (1 - stay_i) e_ij,   τ_j ← h_j stay_j τ_j / p_j + Δt,
/// the hazards only of the states that can be left (a state without exits keeps its row a_ij).
/// stay_j's a_jj is self_transition_over(a_jj, Δt, sample_period). Without durations (the second
/// constructor) there is no hazard: the paper's chain, read in seconds.
/// Construction allocates; predict() does not.
class DurationPrediction {
 public:
  /// transition: K x K, durations: K, sample_period >= 0 (s). Throws mimic::Error (argument) on
  /// a size mismatch or a negative or non-finite sample_period.
  DurationPrediction(const Eigen::MatrixXd& transition, const StateDurations& durations,
                     SelfTransition self = SelfTransition::kept, double sample_period = 0.0);
  /// a_ij alone over time: stay_i = self_transition_over(a_ii, Δt, sample_period), sample_period
  /// > 0. Throws mimic::Error (argument) otherwise.
  DurationPrediction(const Eigen::MatrixXd& transition, double sample_period);

  /// predicted (K) = Σ_i h_i s_ij for a step of dt with dwell times tau (K, advanced in place).
  void predict(const Eigen::Ref<const Eigen::VectorXd>& h, double dt,
               Eigen::Ref<Eigen::VectorXd> tau, Eigen::Ref<Eigen::VectorXd> predicted) noexcept;

 private:
  Eigen::ArrayXd self_;      ///< a_ii, or 1 with SelfTransition::replaced
  Eigen::ArrayXd exits_;     ///< 1 where the state can be left (1 - a_ii > 1e-12), else 0
  Eigen::MatrixXd exit_to_;  ///< e_ij (zero diagonal); a_ij itself for states without exits
  Eigen::ArrayXd mean_, inverse_stddev_;
  bool hazards_ = true;            ///< whether the durations' survival applies
  double inverse_period_ = 0.0;    ///< 1 / sample_period (0: a_ii once per predict)
  Eigen::ArrayXd stay_, leaving_;  ///< scratch, K
};

}  // namespace mimic::math
