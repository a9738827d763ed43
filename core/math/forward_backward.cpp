#include "core/math/forward_backward.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/math/gaussian.hpp"

namespace mimic::math {
namespace {

void check_shapes(const Eigen::VectorXd& log_prior, const Eigen::MatrixXd& log_transition,
                  const Eigen::MatrixXd& log_b) {
  const Eigen::Index K = log_prior.size();
  if (K == 0 || log_transition.rows() != K || log_transition.cols() != K || log_b.rows() != K ||
      log_b.cols() == 0) {
    throw Error("forward_backward: shapes disagree: prior " + std::to_string(K) + ", transition " +
                    std::to_string(log_transition.rows()) + " x " +
                    std::to_string(log_transition.cols()) + ", log_b " +
                    std::to_string(log_b.rows()) + " x " + std::to_string(log_b.cols()),
                ErrorKind::argument);
  }
}

/// Forward pass into log_alpha (K x T, normalised per column) and log_scale (T). Returns
/// Σ log c_t, or -inf as soon as one c_t is zero (the remaining columns are then -inf).
double forward_pass(const Eigen::VectorXd& log_prior, const Eigen::MatrixXd& log_transition,
                    const Eigen::MatrixXd& log_b, Eigen::MatrixXd& log_alpha,
                    Eigen::VectorXd& log_scale) {
  const Eigen::Index K = log_prior.size();
  const Eigen::Index T = log_b.cols();
  log_alpha.setConstant(K, T, -kInf);
  log_scale.setConstant(T, -kInf);
  Eigen::VectorXd terms(K);
  double total = 0.0;
  for (Eigen::Index t = 0; t < T; ++t) {
    if (t == 0) {
      log_alpha.col(0) = log_prior + log_b.col(0);
    } else {
      for (Eigen::Index i = 0; i < K; ++i) {
        terms = log_alpha.col(t - 1) + log_transition.col(i);
        log_alpha(i, t) = log_b(i, t) + log_sum_exp(terms);
      }
    }
    const double c = log_sum_exp(log_alpha.col(t));
    if (std::isnan(c)) {
      throw Error("forward_backward: NaN at sample " + std::to_string(t), ErrorKind::numeric);
    }
    if (!std::isfinite(c)) return -kInf;  // impossible sequence (or +inf densities)
    log_alpha.col(t).array() -= c;
    log_scale[t] = c;
    total += c;
  }
  return total;
}

}  // namespace

ForwardBackwardResult forward_backward(const Eigen::VectorXd& log_prior,
                                       const Eigen::MatrixXd& log_transition,
                                       const Eigen::MatrixXd& log_b) {
  check_shapes(log_prior, log_transition, log_b);
  const Eigen::Index K = log_prior.size();
  const Eigen::Index T = log_b.cols();
  ForwardBackwardResult r;
  r.log_likelihood = forward_pass(log_prior, log_transition, log_b, r.log_alpha, r.log_scale);
  r.gamma = Eigen::MatrixXd::Zero(K, T);
  r.xi_sum = Eigen::MatrixXd::Zero(K, K);
  if (!std::isfinite(r.log_likelihood)) return r;

  Eigen::MatrixXd log_beta(K, T);
  log_beta.col(T - 1).setZero();
  Eigen::VectorXd next(K);  // log b_j(t+1) + log β̂_{t+1}(j) - log c_{t+1}
  Eigen::VectorXd terms(K);
  for (Eigen::Index t = T - 2; t >= 0; --t) {
    next = log_b.col(t + 1) + log_beta.col(t + 1);
    next.array() -= r.log_scale[t + 1];
    for (Eigen::Index i = 0; i < K; ++i) {
      terms = log_transition.row(i).transpose() + next;
      log_beta(i, t) = log_sum_exp(terms);
    }
    // ξ_t(i,j) = α̂_t(i) a_ij b_j(t+1) β̂_{t+1}(j) / c_{t+1}
    for (Eigen::Index i = 0; i < K; ++i) {
      if (r.log_alpha(i, t) == -kInf) continue;
      for (Eigen::Index j = 0; j < K; ++j) {
        const double l = r.log_alpha(i, t) + log_transition(i, j) + next[j];
        if (l > -kInf) r.xi_sum(i, j) += std::exp(l);
      }
    }
  }
  for (Eigen::Index t = 0; t < T; ++t) {
    for (Eigen::Index i = 0; i < K; ++i) {
      const double l = r.log_alpha(i, t) + log_beta(i, t);
      r.gamma(i, t) = l > -kInf ? std::exp(l) : 0.0;
    }
    const double s = r.gamma.col(t).sum();  // 1 up to rounding; renormalise
    if (!(s > 0.0) || !std::isfinite(s)) {
      throw Error("forward_backward: posterior at sample " + std::to_string(t) +
                      " does not normalise (sum " + std::to_string(s) + ")",
                  ErrorKind::numeric);
    }
    r.gamma.col(t) /= s;
  }
  return r;
}

double forward_log_likelihood(const Eigen::VectorXd& log_prior,
                              const Eigen::MatrixXd& log_transition, const Eigen::MatrixXd& log_b) {
  check_shapes(log_prior, log_transition, log_b);
  Eigen::MatrixXd log_alpha;
  Eigen::VectorXd log_scale;
  return forward_pass(log_prior, log_transition, log_b, log_alpha, log_scale);
}

}  // namespace mimic::math
