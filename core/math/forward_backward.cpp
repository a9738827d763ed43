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

/// γ_t normalised (1 up to rounding); throws naming the sample where it cannot be.
void normalise_posterior(Eigen::MatrixXd& gamma) {
  for (Eigen::Index t = 0; t < gamma.cols(); ++t) {
    const double s = gamma.col(t).sum();
    if (!(s > 0.0) || !std::isfinite(s)) {
      throw Error("forward_backward: posterior at sample " + std::to_string(t) +
                      " does not normalise (sum " + std::to_string(s) + ")",
                  ErrorKind::numeric);
    }
    gamma.col(t) /= s;
  }
}

/// What the backward pass of the scaled recursions reuses from the forward pass.
struct ScaledTerms {
  Eigen::MatrixXd a;  ///< a_ij
  Eigen::MatrixXd b;  ///< b̃_i(t) = exp(log b_i(t) - m_t)
};

/// The scaled forward pass in probability space (forward_backward.hpp) into r.alpha,
/// r.log_scale and r.log_likelihood; false when a scale c_t is 0 or not finite (or a sample has
/// no finite density), for the log-space form to decide.
bool scaled_forward(const Eigen::VectorXd& log_prior, const Eigen::MatrixXd& log_transition,
                    const Eigen::MatrixXd& log_b, ForwardBackwardResult& r, ScaledTerms& s) {
  const Eigen::Index K = log_prior.size();
  const Eigen::Index T = log_b.cols();
  // std::exp, not Eigen's vectorised exp: that one clamps its argument near -708, so exp(-inf)
  // would be 1e-308 and a structural zero would no longer be one.
  const auto exp = [](double v) { return std::exp(v); };
  const Eigen::VectorXd prior = log_prior.unaryExpr(exp);
  s.a = log_transition.unaryExpr(exp);
  const Eigen::RowVectorXd m = log_b.colwise().maxCoeff();
  if (!m.allFinite()) return false;
  s.b = (log_b.rowwise() - m).unaryExpr(exp);  // every column's largest entry is 1
  r.alpha.resize(K, T);
  r.log_scale.resize(T);
  double total = 0.0;
  // Plain loops over K: Eigen's dynamic-size products cost more than the arithmetic at K <= 20.
  const double* a = s.a.data();  // a_ji at a[j + i K] (column i: into state i)
  for (Eigen::Index t = 0; t < T; ++t) {
    double* now = r.alpha.col(t).data();
    const double* b = s.b.col(t).data();
    double c = 0.0;
    if (t == 0) {
      for (Eigen::Index i = 0; i < K; ++i) c += now[i] = prior[i] * b[i];
    } else {
      const double* before = r.alpha.col(t - 1).data();
      for (Eigen::Index i = 0; i < K; ++i) {
        double into = 0.0;  // Σ_j α̂_{t-1}(j) a_ji
        for (Eigen::Index j = 0; j < K; ++j) into += before[j] * a[j + i * K];
        c += now[i] = into * b[i];
      }
    }
    if (std::isnan(c))
      throw Error("forward_backward: NaN at sample " + std::to_string(t), ErrorKind::numeric);
    if (!(c > 0.0) || !std::isfinite(c)) return false;
    r.alpha.col(t) /= c;
    r.log_scale[t] = std::log(c) + m[t];
    total += r.log_scale[t];
  }
  r.log_likelihood = total;
  return true;
}

/// The scaled backward pass: γ and Σ_t ξ_t from the forward pass's α̂, a and b̃. β is
/// rescaled at every step so that Σ_i α̂_t(i) β_t(i) = 1 rather than by c_{t+1} (Rabiner's
/// β̂_t(i) grows as 1 / α̂_t(i) where a state is all but ruled out, and overflows once α̂ is
/// below 1e-308). A β scaled per step changes γ_t and ξ_t by a factor per t only, and both are
/// normalised per t (Σ_i γ_t(i) = Σ_ij ξ_t(i,j) = 1), so they are unchanged. False when a
/// step's ξ_t or γ_t vanishes or overflows, for the log-space form to take over.
bool scaled_backward(const ScaledTerms& s, ForwardBackwardResult& r) {
  const Eigen::Index K = r.alpha.rows();
  const Eigen::Index T = r.alpha.cols();
  r.gamma.resize(K, T);
  r.xi_sum = Eigen::MatrixXd::Zero(K, K);
  Eigen::VectorXd beta = Eigen::VectorXd::Ones(K), next(K);
  Eigen::MatrixXd xi(K, K);
  r.gamma.col(T - 1) = r.alpha.col(T - 1);
  const double* a = s.a.data();  // a_ij at a[i + j K]
  for (Eigen::Index t = T - 2; t >= 0; --t) {
    const double* alpha = r.alpha.col(t).data();
    const double* b = s.b.col(t + 1).data();
    for (Eigen::Index j = 0; j < K; ++j) next[j] = b[j] * beta[j];  // b_j(t+1) β_{t+1}(j)
    // ξ_t(i,j) ∝ α̂_t(i) a_ij b_j(t+1) β_{t+1}(j), and β_t(i) = Σ_j a_ij b_j(t+1) β_{t+1}(j).
    beta.setZero();
    double xi_total = 0.0;
    for (Eigen::Index j = 0; j < K; ++j)
      for (Eigen::Index i = 0; i < K; ++i) {
        const double w = a[i + j * K] * next[j];
        beta[i] += w;
        xi_total += xi(i, j) = alpha[i] * w;
      }
    if (!(xi_total > 0.0) || !std::isfinite(xi_total)) return false;
    r.xi_sum += xi / xi_total;
    // A state ruled out at t (α̂_t(i) = 0) enters γ and ξ only through products that are 0
    // whatever its β (α̂_{t-1}(k) a_ki b̃_i(t) <= α̃_t(i) = 0): its β is set to 0, so that it
    // cannot overflow into 0 · inf.
    double* gamma = r.gamma.col(t).data();
    double total = 0.0;  // Σ_i α̂_t(i) β_t(i)
    for (Eigen::Index i = 0; i < K; ++i) {
      if (!(alpha[i] > 0.0)) beta[i] = 0.0;
      total += gamma[i] = alpha[i] * beta[i];
    }
    if (!(total > 0.0) || !std::isfinite(total)) return false;
    beta /= total;
  }
  normalise_posterior(r.gamma);
  return true;
}

}  // namespace

ForwardBackwardResult forward_backward(const Eigen::VectorXd& log_prior,
                                       const Eigen::MatrixXd& log_transition,
                                       const Eigen::MatrixXd& log_b) {
  check_shapes(log_prior, log_transition, log_b);
  ForwardBackwardResult r;
  ScaledTerms terms;
  if (!scaled_forward(log_prior, log_transition, log_b, r, terms) || !scaled_backward(terms, r))
    return forward_backward_log(log_prior, log_transition, log_b);
  return r;
}

ForwardBackwardResult forward_backward_log(const Eigen::VectorXd& log_prior,
                                           const Eigen::MatrixXd& log_transition,
                                           const Eigen::MatrixXd& log_b) {
  check_shapes(log_prior, log_transition, log_b);
  const Eigen::Index K = log_prior.size();
  const Eigen::Index T = log_b.cols();
  ForwardBackwardResult r;
  r.log_space = true;
  Eigen::MatrixXd log_alpha;
  r.log_likelihood = forward_pass(log_prior, log_transition, log_b, log_alpha, r.log_scale);
  r.alpha = log_alpha.unaryExpr([](double v) { return std::exp(v); });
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
      if (log_alpha(i, t) == -kInf) continue;
      for (Eigen::Index j = 0; j < K; ++j) {
        const double l = log_alpha(i, t) + log_transition(i, j) + next[j];
        if (l > -kInf) r.xi_sum(i, j) += std::exp(l);
      }
    }
  }
  for (Eigen::Index t = 0; t < T; ++t) {
    for (Eigen::Index i = 0; i < K; ++i) {
      const double l = log_alpha(i, t) + log_beta(i, t);
      r.gamma(i, t) = l > -kInf ? std::exp(l) : 0.0;
    }
  }
  normalise_posterior(r.gamma);
  return r;
}

double forward_log_likelihood(const Eigen::VectorXd& log_prior,
                              const Eigen::MatrixXd& log_transition, const Eigen::MatrixXd& log_b) {
  check_shapes(log_prior, log_transition, log_b);
  ForwardBackwardResult r;
  ScaledTerms terms;
  if (scaled_forward(log_prior, log_transition, log_b, r, terms)) return r.log_likelihood;
  Eigen::MatrixXd log_alpha;
  Eigen::VectorXd log_scale;
  return forward_pass(log_prior, log_transition, log_b, log_alpha, log_scale);
}

}  // namespace mimic::math
