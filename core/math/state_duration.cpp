#include "core/math/state_duration.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/common/error.hpp"

namespace mimic::math {

StateDurations state_durations(const std::vector<Eigen::VectorXd>& per_demo_seconds) {
  if (per_demo_seconds.empty()) throw Error("state_durations: no demonstrations");
  const Eigen::Index K = per_demo_seconds.front().size();
  if (K < 1) throw Error("state_durations: no states");
  for (const auto& d : per_demo_seconds)
    if (d.size() != K || !d.allFinite() || (d.array() < 0).any())
      throw Error("state_durations: expected " + std::to_string(K) +
                  " finite non-negative durations per demonstration");
  const double M = static_cast<double>(per_demo_seconds.size());
  StateDurations s;
  s.mean = Eigen::VectorXd::Zero(K);
  for (const auto& d : per_demo_seconds) s.mean += d / M;
  Eigen::VectorXd var = Eigen::VectorXd::Zero(K);
  for (const auto& d : per_demo_seconds) var += (d - s.mean).cwiseAbs2() / M;
  s.stddev = var.cwiseSqrt().cwiseMax(kMinDurationSpread * s.mean);
  // A state no demonstration stayed in: a tiny but positive spread keeps η finite.
  const double floor = 1e-6 * std::max(s.mean.maxCoeff(), 1e-6);
  s.stddev = s.stddev.cwiseMax(floor);
  return s;
}

namespace {

constexpr double kAsymptoticZ = 20.0;  ///< above: the Mills ratio's series (hazard)

/// η(τ) = φ(z) / (σ Q(z)), z = (τ - μ) / σ, given 1/σ.
double hazard(double tau, double mean, double inverse_stddev) noexcept {
  const double z = (tau - mean) * inverse_stddev;
  if (z > kAsymptoticZ) {
    // Q(z) / φ(z) = 1/z - 1/z³ + 3/z⁵ - 15/z⁷ + ..., the Mills ratio's asymptotic series (below
    // z = 20 erfc is exact to double precision; φ and Q underflow past z ≈ 37).
    const double iz2 = 1.0 / (z * z);
    return z * inverse_stddev / (1.0 - iz2 + 3.0 * iz2 * iz2 - 15.0 * iz2 * iz2 * iz2);
  }
  const double phi = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
  return phi * inverse_stddev / (0.5 * std::erfc(z / std::numbers::sqrt2));
}

}  // namespace

double gaussian_hazard(double tau, double mean, double stddev) noexcept {
  return hazard(tau, mean, 1.0 / stddev);
}

double self_transition_over(double a_ii, double dt, double sample_period) noexcept {
  // pow(a, 0) = 1 (no time, no jump) also for a_ii = 0, where exp(ln(a_ii) dt / Δt_d) is NaN.
  return sample_period > 0 ? std::pow(a_ii, std::max(dt, 0.0) / sample_period) : a_ii;
}

void duration_transition(const Eigen::Ref<const Eigen::MatrixXd>& transition,
                         const StateDurations& durations,
                         const Eigen::Ref<const Eigen::VectorXd>& tau, double dt,
                         Eigen::Ref<Eigen::MatrixXd> out, SelfTransition self,
                         double sample_period) noexcept {
  const Eigen::Index K = transition.rows();
  for (Eigen::Index i = 0; i < K; ++i) {
    const double a_ii = transition(i, i);
    const double exits = 1.0 - a_ii;
    if (!(exits > 1e-12)) {  // no way out (the last state of a left-right model)
      out.row(i) = transition.row(i);
      continue;
    }
    const double eta = gaussian_hazard(tau(i), durations.mean(i), durations.stddev(i));
    const double stay =
        (self == SelfTransition::kept ? self_transition_over(a_ii, dt, sample_period) : 1.0) *
        std::exp(-eta * dt);
    for (Eigen::Index j = 0; j < K; ++j)
      out(i, j) = j == i ? stay : (1.0 - stay) * transition(i, j) / exits;
  }
}

void advance_dwell_times(const Eigen::Ref<const Eigen::VectorXd>& h,
                         const Eigen::Ref<const Eigen::MatrixXd>& step_transition, double dt,
                         Eigen::Ref<Eigen::VectorXd> tau) noexcept {
  const Eigen::Index K = h.size();
  for (Eigen::Index j = 0; j < K; ++j) {
    const double stayed = h(j) * step_transition(j, j);
    const double mass = step_transition.col(j).dot(h);
    tau(j) = mass > 0 ? (stayed * (tau(j) + dt) + (mass - stayed) * dt) / mass : 0.0;
  }
}

DurationPrediction::DurationPrediction(const Eigen::MatrixXd& transition,
                                       const StateDurations& durations, SelfTransition self,
                                       double sample_period) {
  const Eigen::Index K = transition.rows();
  if (transition.cols() != K || durations.mean.size() != K || durations.stddev.size() != K)
    throw Error("DurationPrediction: " + std::to_string(transition.rows()) + " x " +
                    std::to_string(transition.cols()) + " transitions for " +
                    std::to_string(durations.mean.size()) + " durations",
                ErrorKind::argument);
  if (!(sample_period >= 0.0) || !std::isfinite(sample_period))
    throw Error("DurationPrediction: sample period " + std::to_string(sample_period) +
                    " s, expected a finite number >= 0",
                ErrorKind::argument);
  inverse_period_ = sample_period > 0 ? 1.0 / sample_period : 0.0;
  self_ = transition.diagonal().array();
  exits_ = (1.0 - self_ > 1e-12).cast<double>();
  exit_to_ = transition;
  for (Eigen::Index i = 0; i < K; ++i) {
    if (exits_(i) != 0.0) exit_to_.row(i) /= 1.0 - self_(i);  // else a_ij, as duration_transition
    exit_to_(i, i) = 0.0;
  }
  if (self == SelfTransition::replaced)  // the survival alone where a state can be left
    self_ = (exits_ > 0.0).select(Eigen::ArrayXd::Ones(K), self_);
  mean_ = durations.mean.array();
  inverse_stddev_ = durations.stddev.array().inverse();
  stay_.resize(K);
  leaving_.resize(K);
}

DurationPrediction::DurationPrediction(const Eigen::MatrixXd& transition, double sample_period)
    : DurationPrediction(transition,
                         StateDurations{Eigen::VectorXd::Zero(transition.rows()),
                                        Eigen::VectorXd::Ones(transition.rows())},
                         SelfTransition::kept, sample_period) {
  if (!(sample_period > 0.0))
    throw Error("DurationPrediction: a chain over time needs a sample period > 0",
                ErrorKind::argument);
  hazards_ = false;
}

// stay_i = a_ii exp(-η_i(τ_i) Δt) (a_ii taken as 1 with SelfTransition::replaced); p = h ∘ stay +
// eᵀ (h ∘ (1 - stay)); τ ← h ∘ stay ∘ τ / p + Δt. A state without exits keeps its row a_ij whatever
// its dwell time: its hazard (an erfc and two exps, the costliest part of a step) is not evaluated.
// Plain scalar loops (and below kProductFromStates states plain products): Eigen's dynamic-size
// expressions cost more in setup than in arithmetic at these sizes.
void DurationPrediction::predict(const Eigen::Ref<const Eigen::VectorXd>& h, double dt,
                                 Eigen::Ref<Eigen::VectorXd> tau,
                                 Eigen::Ref<Eigen::VectorXd> predicted) noexcept {
  const Eigen::Index K = h.size();
  for (Eigen::Index i = 0; i < K; ++i) {
    if (exits_(i) != 0.0) {
      // a_ii^(Δt / Δt_d) (self_transition_over, inlined; no pow where a_ii is replaced by 1),
      // times the duration's survival.
      const double self = inverse_period_ > 0 && self_(i) != 1.0
                              ? std::pow(self_(i), dt * inverse_period_)
                              : self_(i);
      stay_(i) =
          hazards_ ? self * std::exp(-hazard(tau(i), mean_(i), inverse_stddev_(i)) * dt) : self;
      leaving_(i) = h(i) * (1.0 - stay_(i));
    } else {  // no way out: the row of a_ij as it is
      stay_(i) = self_(i);
      leaving_(i) = h(i);
    }
  }
  if (K >= kProductFromStates) {
    predicted.noalias() = exit_to_.transpose() * leaving_.matrix();
  } else {
    for (Eigen::Index j = 0; j < K; ++j) {
      const double* e_j = exit_to_.col(j).data();  // e_ij over i
      double arriving = 0.0;
      for (Eigen::Index i = 0; i < K; ++i) arriving += e_j[i] * leaving_(i);
      predicted(j) = arriving;
    }
  }
  for (Eigen::Index j = 0; j < K; ++j) {
    const double stayed = h(j) * stay_(j);
    predicted(j) += stayed;
    tau(j) = predicted(j) > 0 ? stayed * tau(j) / predicted(j) + dt : 0.0;
  }
}

}  // namespace mimic::math
