// The online weights h_i of the real-time loop (Sec. II-A, algorithm notes Sec. 2):
//
//   HMM forward variable  h_{i,1} ∝ Π_i N(x_1; μ_i^x, Σ_i^x),
//                         h_{i,t} ∝ (Σ_j h_{j,t-1} a_ji) N(x_t; μ_i^x, Σ_i^x),
//   spatial (GMM) weights h_i ∝ π_i N(x; μ_i^x, Σ_i^x),
//
// normalised so Σ_i h_i = 1, evaluated on the position marginal only (the caller passes
// log b_i = log N(x_t; μ_i^x, Σ_i^x), e.g. from Gmr::input_log_densities). Every function here
// is real-time safe: no allocation, no exception, never a NaN from finite inputs. When a step
// cannot be computed (all terms underflow, zero predicted mass, NaN input) it says so in its
// status; `ForwardFilter` then falls back to spatial weights for that step and keeps going.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/math/state_duration.hpp"

namespace mimic::math {

enum class ForwardStatus {
  ok,                 ///< h written, log_normalizer finite
  no_predicted_mass,  ///< Σ_j h_{j,t-1} a_ji is zero (or not finite) for every i
  underflow,          ///< every term is zero even in log space (log-sum = -inf)
  invalid_input,      ///< log_b (or a log prior) holds NaN or +inf
};

struct ForwardStep {
  ForwardStatus status = ForwardStatus::ok;
  /// log Σ_i (unnormalised h_i): for the forward step, log p(x_t | x_1..x_{t-1}), the online
  /// log-likelihood increment; -inf when status != ok.
  double log_normalizer = 0.0;
  bool ok() const noexcept { return status == ForwardStatus::ok; }
};

/// One forward-variable step, in place: forward_predict, then forward_correct. h: K (in
/// h_{t-1}, normalised; out h_t), transition: K x K (a_ij = P(j | i), rows sum to 1), log_b: K,
/// workspace: 3K. On a non-ok status h is left unchanged.
ForwardStep forward_step(Eigen::Ref<Eigen::VectorXd> h,
                         const Eigen::Ref<const Eigen::MatrixXd>& transition,
                         const Eigen::Ref<const Eigen::VectorXd>& log_b,
                         Eigen::Ref<Eigen::VectorXd> workspace) noexcept;

/// The prediction: predicted_i = Σ_j h_j a_ji (negative rounding clamped to 0). h, predicted: K.
void forward_predict(const Eigen::Ref<const Eigen::VectorXd>& h,
                     const Eigen::Ref<const Eigen::MatrixXd>& transition,
                     Eigen::Ref<Eigen::VectorXd> predicted) noexcept;

/// The correction: h_i ∝ predicted_i b_i, normalised. predicted: K (>= 0, the mass the
/// prediction gives each state), log_b: K, workspace: 2K (not aliasing predicted). On a non-ok
/// status h is left unchanged. Computes in probability space with log_b shifted by its maximum,
/// and redoes the step in log space if that underflows, so the result matches exact log-space
/// arithmetic.
ForwardStep forward_correct(Eigen::Ref<Eigen::VectorXd> h,
                            const Eigen::Ref<const Eigen::VectorXd>& predicted,
                            const Eigen::Ref<const Eigen::VectorXd>& log_b,
                            Eigen::Ref<Eigen::VectorXd> workspace) noexcept;

/// Spatial weights h_i ∝ exp(log_priors_i) exp(log_b_i). log_priors, log_b, h_out: K.
/// Pass log_priors = 0 (any constant) for the paper's unweighted h_i(x) = N(x; μ_i, Σ_i).
/// On a non-ok status h_out holds the normalised priors (uniform if those are unusable), so it
/// is always a distribution. Also the initial step of the forward variable with log Π.
/// h_out serves as scratch, so it must not alias log_priors or log_b.
ForwardStep spatial_weights(const Eigen::Ref<const Eigen::VectorXd>& log_priors,
                            const Eigen::Ref<const Eigen::VectorXd>& log_b,
                            Eigen::Ref<Eigen::VectorXd> h_out) noexcept;

/// The forward variable over a stream of observations, with the spatial fallback built in.
/// Construction allocates; reset() and update() do not.
class ForwardFilter {
 public:
  struct Update {
    ForwardStatus status = ForwardStatus::ok;  ///< of the HMM step (or of the initial step)
    bool used_fallback = false;   ///< h came from spatial weights with the fallback priors
    double log_normalizer = 0.0;  ///< of whichever computation produced h (-inf if neither)
  };

  /// prior: K (Π), transition: K x K. Throws mimic::Error (argument) on size mismatch,
  /// negative or non-finite entries. The fallback weights default to uniform (h_i ∝ N(x)):
  /// a left-right Π would pin the fallback to state 1.
  ForwardFilter(const Eigen::VectorXd& prior, const Eigen::MatrixXd& transition);

  /// Fallback priors for the spatial step: log weights, K (e.g. log of state occupancies);
  /// normalised on the way in, so the fallback's log normaliser is log Σ_i π_i N(x; i).
  void set_fallback_log_priors(const Eigen::VectorXd& log_priors);

  /// Explicit state durations (state_duration.hpp): from now on update(log_b, dt) makes a state
  /// harder to stay in once it has lasted longer than the demonstrations stayed (dt <= 0: no time
  /// has passed, the dwell times are kept);
  /// `self` says whether a_ii still multiplies the duration's survival (state_duration.hpp).
  void set_durations(const StateDurations& durations, SelfTransition self = SelfTransition::kept);

  /// Read a_ij in seconds (state_duration.hpp, self_transition_over): from now on an update of
  /// dt stays in state i with a_ii^(dt / sample_period) and leaves as a_ij / (1 - a_ii) says, so
  /// the weights move at the demonstrations' pace (sample_period: their sample interval)
  /// whatever the update rate; dt <= 0 moves none. 0 (the default): a_ij once per update.
  /// Throws mimic::Error (argument) on a negative or non-finite period.
  void set_sample_period(double sample_period);

  /// The next update() is the initial step h_1 ∝ Π_i b_i(x_1).
  void reset() noexcept;

  /// Advance by one observation. log_b: K. Never leaves h non-normalised or NaN: if the HMM
  /// step fails, h ∝ fallback_prior_i b_i(x); if that fails too, h keeps its previous value
  /// (the normalised fallback priors before the first step). dt (s) is the time since the
  /// previous observation; it matters only with durations or a sample period set (without,
  /// every update applies a_ij once, whatever dt).
  Update update(const Eigen::Ref<const Eigen::VectorXd>& log_b, double dt = 0.0) noexcept;

  /// τ_i: the expected time spent in state i so far (s), K; zero without durations or a sample
  /// period.
  const Eigen::VectorXd& dwell_times() const noexcept { return tau_; }

  /// Whether the initial step h_1 ∝ Π_i b_i(x_1) has been taken since reset().
  bool started() const noexcept { return started_; }
  /// Current h (K), sums to 1.
  const Eigen::VectorXd& h() const noexcept { return h_; }
  /// Σ of the finite log normalisers of the HMM steps since reset(): log p(x_1..x_t) while no
  /// fallback occurred.
  double log_likelihood() const noexcept { return log_likelihood_; }
  int num_states() const noexcept { return static_cast<int>(h_.size()); }

 private:
  Eigen::VectorXd log_prior_;
  Eigen::MatrixXd transition_;
  Eigen::VectorXd fallback_log_priors_;
  Eigen::VectorXd h_;
  Eigen::VectorXd scratch_;
  Eigen::VectorXd predicted_;  ///< K, the prediction of this step
  Eigen::VectorXd workspace_;
  std::optional<StateDurations> duration_model_;  ///< set_durations'
  SelfTransition self_ = SelfTransition::kept;
  double sample_period_ = 0.0;
  std::optional<DurationPrediction> durations_;  ///< the timed prediction, if either is set
  void make_timed_prediction();
  Eigen::VectorXd tau_;  ///< K, dwell times
  double log_likelihood_ = 0.0;
  bool started_ = false;
};

}  // namespace mimic::math
