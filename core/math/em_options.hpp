// Options and report shared by the two EM fits of mimic: the GMM (fit_gmm) and the HMM
// (Baum-Welch, fit_hmm), Sec. II.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/math/gaussian.hpp"

namespace mimic::math {

/// What an EM fit did. history[0] is the log-likelihood of the initial model, history[i] the
/// one after EM iteration i, so history.size() == iterations + 1 and log_likelihood ==
/// history.back() is the log-likelihood of the returned model.
struct FitReport {
  int iterations = 0;
  double log_likelihood = 0;
  std::vector<double> history;
  bool converged = false;  ///< stopped on the tolerance, not on max_iterations
};

struct EmOptions {
  int num_states = 4;
  int max_iterations = 200;
  /// Convergence is not tested before this many iterations.
  int min_iterations = 5;
  /// Stop when (LL_i - LL_{i-1}) / |LL_{i-1}| < tolerance (a decrease also stops).
  double tolerance = 1e-4;
  /// Ridge added to the diagonal of every covariance at every M-step: regularization times the
  /// data's variance (per dimension, or their mean; ridge_scale) + regularization_floor, see
  /// covariance_ridges().
  double regularization = 1e-6;
  double regularization_floor = 1e-9;
  RidgeScale ridge_scale = RidgeScale::mean_variance;
  /// Shrinkage of every state's covariance towards its own diagonal at every M-step:
  /// Σ_i += state_regularization * diag(Σ_i), see detail::shrink_to_diagonal().
  double state_regularization = 0.0;
  /// Seed of the k-means++ initialisation.
  uint64_t seed = 1;
  enum class Init { kmeans, kbins } init = Init::kmeans;
  /// k-means on the standardised data (standardized_rows), then the Gaussians of its clusters
  /// on the data itself. Off by default: the paper's k-means works on [x; ẋ] as it is.
  bool standardize_kmeans = false;
  /// Called with (0, LL of the initial model), then after every iteration. Off the real-time
  /// path; may throw (the exception propagates out of the fit).
  std::function<void(int iteration, double log_likelihood)> on_iteration;
};

}  // namespace mimic::math
