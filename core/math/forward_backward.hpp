// The forward-backward recursions of Baum-Welch (Rabiner 1989, ref. [19] of the paper), in
// log space with Rabiner's per-step normalisation:
//
//   log α̂_1(i) = log Π_i + log b_i(1) - log c_1
//   log α̂_t(i) = log b_i(t) + LSE_j(log α̂_{t-1}(j) + log a_ji) - log c_t
//   log β̂_T(i) = 0,  log β̂_t(i) = LSE_j(log a_ij + log b_j(t+1) + log β̂_{t+1}(j)) - log c_{t+1}
//   γ_t(i) = α̂_t(i) β̂_t(i),   ξ_t(i,j) = α̂_t(i) a_ij b_j(t+1) β̂_{t+1}(j) / c_{t+1}
//   log p(x_1..x_T) = Σ_t log c_t
//
// where c_t makes α̂_t sum to 1. Structural zeros (Π_i = 0, a_ij = 0) are log(0) = -inf and stay
// exactly zero in γ and ξ, which is what keeps a left-right model left-right. Used offline
// (fitting, evaluation); allocates.
#pragma once

#include <Eigen/Core>
#include <limits>

namespace mimic::math {

/// Log space: log 0 = -kInf.
inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct ForwardBackwardResult {
  Eigen::MatrixXd log_alpha;  ///< K x T, log α̂ (each column sums to 1 in probability)
  Eigen::VectorXd log_scale;  ///< T, log c_t
  Eigen::MatrixXd gamma;      ///< K x T, P(s_t = i | x_1..x_T), columns sum to 1
  Eigen::MatrixXd xi_sum;     ///< K x K, Σ_{t<T} ξ_t(i,j): expected transition counts
  double log_likelihood = 0;  ///< log p(x_1..x_T); -inf if the sequence is impossible
};

/// log_prior: K (entries may be -inf), log_transition: K x K (log a_ij, may be -inf),
/// log_b: K x T (log densities of each state at each sample). If the sequence is impossible
/// under the model (log_likelihood = -inf) gamma and xi_sum are zero.
ForwardBackwardResult forward_backward(const Eigen::VectorXd& log_prior,
                                       const Eigen::MatrixXd& log_transition,
                                       const Eigen::MatrixXd& log_b);

/// The forward pass alone: log p(x_1..x_T). Same arguments as forward_backward().
double forward_log_likelihood(const Eigen::VectorXd& log_prior,
                              const Eigen::MatrixXd& log_transition, const Eigen::MatrixXd& log_b);

}  // namespace mimic::math
