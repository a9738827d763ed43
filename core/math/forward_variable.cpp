#include "core/math/forward_variable.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/math/forward_backward.hpp"
#include "core/math/gaussian.hpp"
#include "core/math/vector_exp.hpp"

namespace mimic::math {
namespace {

bool is_nan_or_pos_inf(double v) noexcept { return std::isnan(v) || v == kInf; }

}  // namespace

// The prediction, Σ_j h_{j,t-1} a_ji for every i (negative rounding clamped to 0).
void forward_predict(const Eigen::Ref<const Eigen::VectorXd>& h,
                     const Eigen::Ref<const Eigen::MatrixXd>& transition,
                     Eigen::Ref<Eigen::VectorXd> predicted) noexcept {
  const Eigen::Index K = h.size();
  if (K >= kProductFromStates) {
    predicted.noalias() = transition.transpose() * h;
  } else {  // plain loops: Eigen's GEMV dispatch costs more than K² multiply-adds here
    for (Eigen::Index j = 0; j < K; ++j) {  // column j of a: the transitions into j
      const double* a_j = transition.col(j).data();
      double p = 0.0;
      for (Eigen::Index i = 0; i < K; ++i) p += a_j[i] * h[i];
      predicted[j] = p;
    }
  }
  for (Eigen::Index i = 0; i < K; ++i)
    if (predicted[i] < 0.0) predicted[i] = 0.0;
}

// h_{i,t} ∝ (Σ_j h_{j,t-1} a_ji) N(x_t; μ_i^x, Σ_i^x), Sec. II-A (forward variable [19]).
ForwardStep forward_step(Eigen::Ref<Eigen::VectorXd> h,
                         const Eigen::Ref<const Eigen::MatrixXd>& transition,
                         const Eigen::Ref<const Eigen::VectorXd>& log_b,
                         Eigen::Ref<Eigen::VectorXd> workspace) noexcept {
  const Eigen::Index K = h.size();
  auto predicted = workspace.head(K);
  forward_predict(h, transition, predicted);
  return forward_correct(h, predicted, log_b, workspace.tail(2 * K));
}

// The correction: h_i ∝ p_i b_i, with p_i the predicted mass.
ForwardStep forward_correct(Eigen::Ref<Eigen::VectorXd> h,
                            const Eigen::Ref<const Eigen::VectorXd>& predicted,
                            const Eigen::Ref<const Eigen::VectorXd>& log_b,
                            Eigen::Ref<Eigen::VectorXd> workspace) noexcept {
  const Eigen::Index K = h.size();
  ForwardStep step{ForwardStatus::ok, -kInf};
  double mass = 0.0;
  for (Eigen::Index i = 0; i < K; ++i) mass += predicted[i];
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    step.status = ForwardStatus::no_predicted_mass;
    return step;
  }
  double max_log_b = -kInf;  // over the states that receive predicted mass
  for (Eigen::Index i = 0; i < K; ++i) {
    if (is_nan_or_pos_inf(log_b[i])) {
      step.status = ForwardStatus::invalid_input;
      return step;
    }
    if (predicted[i] > 0.0) max_log_b = std::max(max_log_b, log_b[i]);
  }
  if (max_log_b == -kInf) {
    step.status = ForwardStatus::underflow;
    return step;
  }
  // Probability space, densities scaled by exp(-max_log_b) so the best state's factor is 1.
  auto shifted = workspace.head(K).array(), factor = workspace.tail(K).array();
  shifted = log_b.array() - max_log_b;
  exp_into(shifted, factor);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < K; ++i) {
    workspace[i] = predicted[i] > 0.0 ? predicted[i] * factor[i] : 0.0;
    sum += workspace[i];
  }
  if (sum >= std::numeric_limits<double>::min()) {
    h = workspace.head(K) / sum;
    step.log_normalizer = max_log_b + std::log(sum);
    return step;
  }
  // The scaled sum underflowed (mass only on states far worse than the best one): log space.
  for (Eigen::Index i = 0; i < K; ++i)
    workspace[i] = predicted[i] > 0.0 ? std::log(predicted[i]) + log_b[i] : -kInf;
  const double lse = log_sum_exp(workspace.head(K));
  if (!std::isfinite(lse)) {
    step.status = ForwardStatus::underflow;
    return step;
  }
  for (Eigen::Index i = 0; i < K; ++i) h[i] = std::exp(workspace[i] - lse);
  step.log_normalizer = lse;
  return step;
}

// h_i ∝ π_i N(x; μ_i^x, Σ_i^x), the GMR weights of Sec. II-A (with priors, notes Sec. 2).
ForwardStep spatial_weights(const Eigen::Ref<const Eigen::VectorXd>& log_priors,
                            const Eigen::Ref<const Eigen::VectorXd>& log_b,
                            Eigen::Ref<Eigen::VectorXd> h_out) noexcept {
  const Eigen::Index K = h_out.size();
  ForwardStep step{ForwardStatus::ok, -kInf};
  bool valid = true;
  for (Eigen::Index i = 0; i < K; ++i) {
    if (is_nan_or_pos_inf(log_b[i]) || is_nan_or_pos_inf(log_priors[i])) valid = false;
    h_out[i] = log_priors[i] + log_b[i];
  }
  const double lse = valid ? log_sum_exp(h_out) : std::numeric_limits<double>::quiet_NaN();
  if (valid && std::isfinite(lse)) {
    for (Eigen::Index i = 0; i < K; ++i) h_out[i] = std::exp(h_out[i] - lse);
    step.log_normalizer = lse;
    return step;
  }
  step.status = valid ? ForwardStatus::underflow : ForwardStatus::invalid_input;
  // Fallback content: the normalised priors, or uniform if they are unusable.
  bool priors_ok = true;
  for (Eigen::Index i = 0; i < K; ++i) {
    if (is_nan_or_pos_inf(log_priors[i])) priors_ok = false;
  }
  const double prior_lse = priors_ok ? log_sum_exp(log_priors) : -kInf;
  for (Eigen::Index i = 0; i < K; ++i) {
    h_out[i] = std::isfinite(prior_lse) ? std::exp(log_priors[i] - prior_lse)
                                        : 1.0 / static_cast<double>(K);
  }
  return step;
}

ForwardFilter::ForwardFilter(const Eigen::VectorXd& prior, const Eigen::MatrixXd& transition) {
  const Eigen::Index K = prior.size();
  if (K == 0) throw Error("ForwardFilter: empty prior", ErrorKind::argument);
  if (transition.rows() != K || transition.cols() != K) {
    throw Error("ForwardFilter: transition is " + std::to_string(transition.rows()) + " x " +
                    std::to_string(transition.cols()) + " for " + std::to_string(K) + " states",
                ErrorKind::argument);
  }
  if (!prior.allFinite() || (prior.array() < 0.0).any() || !(prior.sum() > 0.0)) {
    throw Error("ForwardFilter: prior must be finite, >= 0 and not all zero", ErrorKind::argument);
  }
  if (!transition.allFinite() || (transition.array() < 0.0).any()) {
    throw Error("ForwardFilter: transition must be finite and >= 0", ErrorKind::argument);
  }
  log_prior_ = prior.array().log();
  transition_ = transition;
  fallback_log_priors_ = Eigen::VectorXd::Constant(K, -std::log(static_cast<double>(K)));
  h_ = Eigen::VectorXd::Constant(K, 1.0 / static_cast<double>(K));
  scratch_.resize(K);
  predicted_.resize(K);
  workspace_.resize(2 * K);
  tau_ = Eigen::VectorXd::Zero(K);
  reset();
}

void ForwardFilter::set_durations(const StateDurations& durations, SelfTransition self) {
  if (durations.mean.size() != h_.size() || durations.stddev.size() != h_.size() ||
      !durations.mean.allFinite() || !durations.stddev.allFinite() ||
      (durations.mean.array() < 0).any() || !(durations.stddev.array() > 0).all())
    throw Error("ForwardFilter: durations need " + std::to_string(h_.size()) +
                    " finite means >= 0 and spreads > 0",
                ErrorKind::argument);
  duration_model_ = durations;
  self_ = self;
  make_timed_prediction();
}

void ForwardFilter::set_sample_period(double sample_period) {
  if (!(sample_period >= 0.0) || !std::isfinite(sample_period))
    throw Error("ForwardFilter: sample period " + std::to_string(sample_period) +
                    " s, expected a finite number >= 0",
                ErrorKind::argument);
  sample_period_ = sample_period;
  make_timed_prediction();
}

void ForwardFilter::make_timed_prediction() {
  if (duration_model_)
    durations_.emplace(transition_, *duration_model_, self_, sample_period_);
  else if (sample_period_ > 0)
    durations_.emplace(transition_, sample_period_);
  else
    durations_.reset();
  reset();
}

void ForwardFilter::set_fallback_log_priors(const Eigen::VectorXd& log_priors) {
  if (log_priors.size() != h_.size()) {
    throw Error("ForwardFilter: " + std::to_string(log_priors.size()) +
                    " fallback log priors for " + std::to_string(h_.size()) + " states",
                ErrorKind::argument);
  }
  if (log_priors.array().isNaN().any() || (log_priors.array() == kInf).any() ||
      !std::isfinite(log_sum_exp(log_priors))) {
    throw Error("ForwardFilter: fallback log priors must not be NaN, +inf or all -inf",
                ErrorKind::argument);
  }
  fallback_log_priors_ = log_priors.array() - log_sum_exp(log_priors);  // normalised
  reset();
}

void ForwardFilter::reset() noexcept {
  const double lse = log_sum_exp(fallback_log_priors_);
  for (Eigen::Index i = 0; i < h_.size(); ++i) h_[i] = std::exp(fallback_log_priors_[i] - lse);
  log_likelihood_ = 0.0;
  tau_.setZero();
  started_ = false;
}

ForwardFilter::Update ForwardFilter::update(const Eigen::Ref<const Eigen::VectorXd>& log_b,
                                            double dt) noexcept {
  ForwardStep step;
  if (!started_) {
    step = spatial_weights(log_prior_, log_b, scratch_);  // h_{i,1} ∝ Π_i N(x_1)
    if (step.ok()) h_ = scratch_;
  } else {
    // With durations: the transitions given how long each state has lasted. dt <= 0 (or NaN, or
    // an infinite step, which no chain can take):
    // no time has passed and no state ages (with SelfTransition::replaced no mass moves; with
    // kept, a_ii still applies, as it does at every update, unless it is read in seconds).
    if (durations_)
      durations_->predict(h_, dt > 0.0 && dt < kInf ? dt : 0.0, tau_, predicted_);
    else
      forward_predict(h_, transition_, predicted_);
    step = forward_correct(h_, predicted_, log_b, workspace_);
  }
  if (step.ok()) {
    started_ = true;
    log_likelihood_ += step.log_normalizer;
    return Update{ForwardStatus::ok, false, step.log_normalizer};
  }
  const ForwardStep fallback = spatial_weights(fallback_log_priors_, log_b, scratch_);
  if (fallback.ok()) {
    h_ = scratch_;
    started_ = true;
    return Update{step.status, true, fallback.log_normalizer};
  }
  return Update{step.status, false, -kInf};  // h keeps its previous (normalised) value
}

}  // namespace mimic::math
