// The forward-backward recursions of Baum-Welch (Rabiner 1989, ref. [19] of the paper), with
// Rabiner's per-step normalisation:
//
//   α̂_1(i) = Π_i b_i(1) / c_1,   α̂_t(i) = b_i(t) Σ_j α̂_{t-1}(j) a_ji / c_t
//   β̂_T(i) = 1,                  β̂_t(i) = Σ_j a_ij b_j(t+1) β̂_{t+1}(j) / c_{t+1}
//   γ_t(i) = α̂_t(i) β̂_t(i),     ξ_t(i,j) = α̂_t(i) a_ij b_j(t+1) β̂_{t+1}(j) / c_{t+1}
//   log p(x_1..x_T) = Σ_t log c_t
//
// where c_t makes α̂_t sum to 1. Two forms of the same recursions:
// - forward_backward() runs them in probability space (issue 13: matrix-vector products, and
//   one exp per state and sample instead of K per transition). The densities enter as
//   b̃_i(t) = exp(log b_i(t) - m_t), m_t = max_i log b_i(t), so every column's largest entry is
//   1 and no column underflows however long the sequence or far the sample; m_t is added back
//   to log c_t. The backward pass rescales β at every step so that Σ_i α̂_t(i) β_t(i) = 1, not
//   by c_{t+1} (Rabiner's β̂ overflows where a state is all but ruled out), and normalises γ_t
//   and ξ_t per t, which such a rescaling leaves unchanged. Should a scale still come out 0 or
//   overflow (a sample that only states the chain cannot reach explain, by more than e^-745 over
//   the others), the sequence is run again in log space, which tells an impossible sequence from
//   an unlikely one.
// - forward_backward_log() runs them in log space with log-sum-exp (the reference; slower).
// Structural zeros (Π_i = 0, a_ij = 0) are log(0) = -inf, exp(-inf) = 0, and stay exactly zero in
// γ and ξ, which is what keeps a left-right model left-right. Used offline (fitting,
// evaluation); allocates.
#pragma once

#include <Eigen/Core>
#include <limits>

namespace mimic::math {

/// Log space: log 0 = -kInf.
inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct ForwardBackwardResult {
  Eigen::MatrixXd alpha;      ///< K x T, α̂ (each column sums to 1)
  Eigen::VectorXd log_scale;  ///< T, log c_t (of the densities as given)
  Eigen::MatrixXd gamma;      ///< K x T, P(s_t = i | x_1..x_T), columns sum to 1
  Eigen::MatrixXd xi_sum;     ///< K x K, Σ_{t<T} ξ_t(i,j): expected transition counts
  double log_likelihood = 0;  ///< log p(x_1..x_T); -inf if the sequence is impossible
  bool log_space = false;     ///< computed in log space (forward_backward_log, or its fallback)
};

/// log_prior: K (entries may be -inf), log_transition: K x K (log a_ij, may be -inf),
/// log_b: K x T (log densities of each state at each sample). If the sequence is impossible
/// under the model (log_likelihood = -inf) gamma and xi_sum are zero.
ForwardBackwardResult forward_backward(const Eigen::VectorXd& log_prior,
                                       const Eigen::MatrixXd& log_transition,
                                       const Eigen::MatrixXd& log_b);

/// The same in log space (the reference forward_backward() equals to rounding).
ForwardBackwardResult forward_backward_log(const Eigen::VectorXd& log_prior,
                                           const Eigen::MatrixXd& log_transition,
                                           const Eigen::MatrixXd& log_b);

/// The forward pass alone: log p(x_1..x_T). Same arguments as forward_backward().
double forward_log_likelihood(const Eigen::VectorXd& log_prior,
                              const Eigen::MatrixXd& log_transition, const Eigen::MatrixXd& log_b);

}  // namespace mimic::math
