#include "hmm_retrieval.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/common/error.hpp"
#include "core/math/gaussian.hpp"
#include "core/math/state_contraction.hpp"
#include "core/sdk/boundary.hpp"
#include "core/sdk/encoder_step.hpp"

namespace mimic::hmm {

namespace {

std::vector<int> range(int from, int to) {
  std::vector<int> v(static_cast<std::size_t>(to - from));
  std::iota(v.begin(), v.end(), from);
  return v;
}

bool finite(const Eigen::VectorXd& v) { return v.allFinite(); }

/// A*_i for each terminal state, contracting at least at terminal_rate / the demonstrations'
/// mean duration.
std::vector<math::TerminalSystem> anchored_systems(const HmmModel& m, const HmmConfig& config,
                                                   const std::vector<char>& terminal) {
  std::vector<math::TerminalSystem> systems(terminal.size());
  math::TerminalOptions o;
  o.min_contraction = config.terminal_rate / m.mean_duration;
  for (std::size_t i = 0; i < terminal.size(); ++i)
    if (terminal[i]) systems[i] = math::terminal_system(m.hmm.states[i], m.goal, o);
  return systems;
}

std::vector<math::Gaussian> effective_states(const HmmModel& m, const HmmConfig& config,
                                             const std::vector<math::TerminalSystem>& systems) {
  std::vector<math::Gaussian> states = m.hmm.states;
  const double max_expansion = config.max_state_expansion / m.mean_duration;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (systems[i].A.size() > 0)
      states[i] = systems[i].gaussian;
    else if (std::isfinite(max_expansion)) {
      if (config.state_bound == HmmConfig::StateBound::poles)
        states[i] = math::bound_state_poles(states[i], max_expansion).gaussian;
      else if (config.state_bound == HmmConfig::StateBound::symmetric_part ||
               math::bound_state_poles(states[i],
                                       max_expansion + kNegligibleExpansion / m.mean_duration)
                   .bounded)
        states[i] = math::bound_state_expansion(states[i], max_expansion).gaussian;
    }
  }
  return states;
}

}  // namespace

std::vector<char> terminal_states(const HmmModel& m, const HmmConfig& config) {
  std::vector<char> t(static_cast<std::size_t>(m.num_states()), 0);
  if (config.convergence == Convergence::none || config.convergence == Convergence::lyapunov)
    return t;
  for (int i = 0; i < m.num_states(); ++i)
    t[static_cast<std::size_t>(i)] =
        config.convergence == Convergence::all_states || m.end_occupancy(i) * m.num_demos >= 0.5;
  return t;
}

Retrieval::Retrieval(const HmmModel& m, const HmmConfig& config)
    : D_(m.dim),
      K_(m.num_states()),
      config_(config),
      terminal_(terminal_states(m, config)),
      terminal_systems_(anchored_systems(m, config, terminal_)),
      states_(effective_states(m, config, terminal_systems_)),
      goal_(m.goal),
      velocity_given_position_(states_, range(0, m.dim), range(m.dim, 2 * m.dim)),
      position_given_velocity_(states_, range(m.dim, 2 * m.dim), range(0, m.dim)),
      filter_(m.hmm.prior, m.hmm.transition) {
  log_pi_ = config.spatial_priors ? Eigen::VectorXd(m.occupancy.array().max(1e-300).log())
                                  : Eigen::VectorXd::Zero(K_);
  filter_.set_fallback_log_priors(log_pi_);
  if (config.duration == HmmConfig::Duration::demonstrated)
    filter_.set_durations(m.durations, math::SelfTransition::kept);
  if (config.duration == HmmConfig::Duration::semi_markov)
    filter_.set_durations(m.durations, math::SelfTransition::replaced);
  if (config.forward_time == HmmConfig::ForwardTime::seconds && m.sample_interval > 0) {
    sample_period_ = m.sample_interval;  // Δt_d, the demonstrations' median sample interval
    filter_.set_sample_period(sample_period_);
  }
  centres_.resize(D_, K_);
  std::vector<math::GaussianDensity> densities;
  for (int i = 0; i < K_; ++i) {
    centres_.col(i) = m.hmm.states[static_cast<std::size_t>(i)].mean.head(D_);
    position_covariances_.push_back(
        m.hmm.states[static_cast<std::size_t>(i)].covariance.topLeftCorner(D_, D_));
    densities.push_back(velocity_given_position_.input_density(i));
  }
  bounds_ = math::likelihood_bounds(densities, m.workspace);  // Eq. (4), W a box
  if (config.workspace == Workspace::box && config.likelihood_min == LikelihoodMin::closest &&
      config.likelihood == Likelihood::closest) {
    bounds_.min = math::closest_likelihood_min(densities, m.workspace);  // min over W of L(x)
    bounds_.exact_min = false;
  }
  if (config.workspace == Workspace::demos) {  // W = the demonstrated positions
    bounds_.min =
        config.likelihood == Likelihood::closest ? m.demos_min_closest : m.demos_min_mixture;
    bounds_.exact_min = true;
  }
  if (config.likelihood ==
      Likelihood::mixture) {  // L_max of the mixture reading: its highest sampled peak
    double best = -INFINITY;
    Eigen::VectorXd ws(D_), lb(K_);
    for (int j = 0; j < K_; ++j) {
      for (int i = 0; i < K_; ++i)
        lb(i) = densities[static_cast<std::size_t>(i)].log_density(centres_.col(j), ws);
      best = std::max(best, math::log_sum_exp(log_pi_ + lb));
    }
    bounds_.max = best;
  }
  if (!(bounds_.max > bounds_.min))
    bounds_.min = bounds_.max - 1.0;  // degenerate: avoid a zero range
  // A terminal state's position target is x̂_i = g + A*_i⁻¹ u in place of its GMR of x given u
  // (the equilibrium of its anchored system, terminal_dynamics.hpp): set as its linear system in
  // Appendix A's mixture, so a step pays nothing for it.
  for (int i = 0; i < K_; ++i)
    if (terminal_[static_cast<std::size_t>(i)])
      position_given_velocity_.set_system(
          i, terminal_systems_[static_cast<std::size_t>(i)].A_inverse, goal_);
  ws_v_ = velocity_given_position_.make_workspace();
  ws_x_ = position_given_velocity_.make_workspace();
  x_.setZero(D_);
  v_.setZero(D_);
  log_b_.setZero(K_);
  log_b_scaled_.setZero(K_);
  lyapunov_rate_ = config.terminal_rate / m.mean_duration;
  if (std::isfinite(m.demos_min_closest)) demos_floor_ = m.demos_min_closest;
  for (const auto& t : terminal_systems_)
    if (t.A.size() > 0) {
      const Eigen::VectorXcd poles = t.A.eigenvalues();
      terminal_poles_.insert(terminal_poles_.end(), poles.data(), poles.data() + poles.size());
    }
  // CLF-DM's correction leaves at most -c e along the error e: a pole -c for the same check.
  if (config.convergence == Convergence::lyapunov) terminal_poles_.emplace_back(-lyapunov_rate_);
  // β = (K / T̄) min(1, 2 / D) for "per_state": one state's visit weighs as one observation of
  // a 2-D position.
  forward_likelihood_scale_ =
      config.forward_likelihood_scale == kPerStateScale
          ? std::min(1.0, K_ * static_cast<double>(m.num_demos) /
                              static_cast<double>(std::max<int64_t>(m.num_samples, 1)) *
                              std::min(1.0, 2.0 / D_))
          : config.forward_likelihood_scale;
  h_.setZero(K_);
  x_hat_.setZero(D_);
  v_hat_.setZero(D_);
  u_.setZero(D_);
  cov_x_.setZero(D_, D_);
  cov_v_.setZero(D_, D_);
}

// CLF-DM (Khansari-Zadeh & Billard 2014) with V = ||x - g||²: where V̇ = 2 eᵀ ẋ̂ exceeds
// -ρ(x) = -2 c V, ẋ̂ loses the component along ∇V = 2 e that makes it so (the smallest change that
// restores V̇ = -ρ). c = terminal_rate / T.
void Retrieval::lyapunov_correction() noexcept {
  u_ = x_ - goal_;  // e
  const double ee = u_.squaredNorm();
  if (!(ee > 0)) {
    v_hat_.setZero();
    return;
  }
  const double excess = u_.dot(v_hat_) + lyapunov_rate_ * ee;  // (V̇ + ρ) / 2
  if (excess > 0) v_hat_ -= (excess / ee) * u_;
}

// A step of dt follows the goal-anchored field ẋ̂ = A*(x - g) as x ← x + dt A*(x - g) (with the
// velocity controller, or adaptive PD at its κV = 1/Δt, the velocity is ẋ̂ after one step): the
// error shrinks only if every pole λ of A* has |1 + dt λ| < 1. A terminal_rate too high for dt
// (e.g. 1000 with T = 0.6 s, dt = 3 ms) would otherwise diverge at the goal, to "not finite" a
// few steps later. Checked once per dt. (A controller with a slower fixed κV follows a
// different loop, which such fast poles make oscillate as well.)
bool Retrieval::euler_stable(double dt) noexcept {
  if (!(dt > 0) || dt == checked_dt_) return true;
  for (const std::complex<double>& pole : terminal_poles_)
    if (!(std::abs(1.0 + dt * pole) < 1.0)) return false;
  checked_dt_ = dt;
  return true;
}

Eigen::VectorXd Retrieval::field_velocity(const Eigen::VectorXd& x) const {
  if (x.size() != D_)
    throw Error("point has dimension " + std::to_string(x.size()) +
                " but the model has D = " + std::to_string(D_));
  auto ws = velocity_given_position_.make_workspace();
  Eigen::VectorXd log_b(K_), h(K_), v(D_);
  velocity_given_position_.input_log_densities(x, log_b, ws);
  math::spatial_weights(log_pi_, log_b, h);
  velocity_given_position_.predict(x, h, v, nullptr, ws);  // Eq. (2)
  return v;
}

void Retrieval::reset() noexcept {
  filter_.reset();
  joined_ = false;
  fallbacks_ = 0;
}

mimic_status Retrieval::step(const mimic_state& now, double dt, mimic_target& out,
                             mimic_error* err) noexcept {
  using sdk::fail;
  if (const mimic_status s = sdk::read_position(now, out, D_, x_, "hmm", err); s != MIMIC_OK)
    return s;
  for (int d = 0; d < D_; ++d) v_(d) = now.velocity ? now.velocity[d] : 0.0;
  if (!finite(v_)) return fail(err, MIMIC_E_NUMERIC, "hmm", "step: state is not finite");
  if (!euler_stable(dt))
    return fail(err, MIMIC_E_ARGUMENT, "hmm",
                "step: the goal-anchored states contract faster than a step of this dt can "
                "follow (|1 + dt λ| >= 1 for a pole λ of A*): lower encoder.terminal_rate or "
                "reproduction.dt");

  // Weights h_i on the position marginal (Sec. II-A).
  velocity_given_position_.input_log_densities(x_, log_b_, ws_v_);
  if (config_.weights == Weights::forward) {
    // The observation term of the forward variable, scaled by β against the transitions, and
    // with forward_time = "seconds" by Δt / Δt_d: β is per demonstrated sample interval. The
    // initial step h_1 ∝ Π_i N(x_1)^β spans no interval: the first observation weighs as one.
    // (β = 0 would make 0 · (-inf) a NaN where a density underflows: the transitions alone.)
    const double steps = sample_period_ > 0 && filter_.started()
                             ? (dt > 0 && std::isfinite(dt) ? dt / sample_period_ : 0.0)
                             : 1.0;
    // observation_outside: outside the demonstrated region (L(x) below every demonstrated
    // position's) the position tells the states apart only by how far each is, so the least
    // unlikely state would hold the weights, and its linear system may lead further out.
    const bool inside = log_b_.maxCoeff() >= demos_floor_;
    joined_ = joined_ || inside;
    const bool read =
        inside || config_.observation_outside == HmmConfig::ObservationOutside::read ||
        (config_.observation_outside == HmmConfig::ObservationOutside::ignored_once_joined &&
         !joined_);
    if (read && forward_likelihood_scale_ * steps > 0)
      log_b_scaled_ = (forward_likelihood_scale_ * steps) * log_b_;
    else
      log_b_scaled_.setZero();  // the transitions (and durations) alone
    const auto update = filter_.update(log_b_scaled_, dt);
    if (update.used_fallback) ++fallbacks_;
    h_ = filter_.h();
  } else {
    math::spatial_weights(log_pi_, log_b_, h_);
  }

  const bool want_cov_v = out.velocity_covariance != nullptr;
  const bool want_cov_x = out.position_covariance != nullptr;
  velocity_given_position_.predict(x_, h_, v_hat_, want_cov_v ? &cov_v_ : nullptr,
                                   ws_v_);  // Eq. (1)
  if (config_.convergence == Convergence::lyapunov) lyapunov_correction();
  if (config_.target_position == TargetPosition::gmr_on_velocity) {
    position_given_velocity_.predict(v_, h_, x_hat_, want_cov_x ? &cov_x_ : nullptr,
                                     ws_x_);  // Appendix A
  } else if (config_.target_position == TargetPosition::gmr_on_desired_velocity) {
    position_given_velocity_.predict(v_hat_, h_, x_hat_, want_cov_x ? &cov_x_ : nullptr, ws_x_);
  } else {
    x_hat_.noalias() = centres_ * h_;  // Σ h_i μ_i^x
    for (int i = 0; i < K_; ++i)       // a terminal state's centre is the goal
      if (terminal_[static_cast<std::size_t>(i)]) x_hat_ += h_(i) * (goal_ - centres_.col(i));
    if (want_cov_x) {
      cov_x_.setZero();
      for (int i = 0; i < K_; ++i)
        cov_x_ += h_(i) * position_covariances_[static_cast<std::size_t>(i)];
    }
  }

  // L(x) of Eq. (4).
  double L = log_b_.maxCoeff();
  if (config_.likelihood == Likelihood::mixture) {
    double m = -INFINITY;
    for (int i = 0; i < K_; ++i) m = std::max(m, log_pi_(i) + log_b_(i));
    double s = 0.0;
    for (int i = 0; i < K_; ++i) s += std::exp(log_pi_(i) + log_b_(i) - m);
    L = m + std::log(s);
  }
  if (std::isnan(L)) L = -INFINITY;  // far from every Gaussian: the adaptive gain saturates

  if (!finite(x_hat_) || !finite(v_hat_) || !finite(h_))
    return fail(err, MIMIC_E_NUMERIC, "hmm", "step: GMR produced a non-finite target");

  out.valid = 0;
  sdk::write_position_velocity(out, x_hat_, v_hat_);
  if (want_cov_x) {
    Eigen::Map<Eigen::MatrixXd>(out.position_covariance, D_, D_) = cov_x_;
    out.valid |= MIMIC_TARGET_POSITION_COVARIANCE;
  }
  if (want_cov_v) {
    Eigen::Map<Eigen::MatrixXd>(out.velocity_covariance, D_, D_) = cov_v_;
    out.valid |= MIMIC_TARGET_VELOCITY_COVARIANCE;
  }
  sdk::write_log_likelihood(out, L, bounds_.min, bounds_.max);
  sdk::write_weights(out, h_);
  return MIMIC_OK;
}

}  // namespace mimic::hmm
