// Bayesian information criterion for choosing the number of states K (Sec. V; algorithm
// notes Sec. 1): BIC = -2 LL + n_p ln N, lower is better, with full covariances.
#pragma once

#include <cstdint>

namespace mimic::math {

/// Free parameters of a K-state HMM with full-covariance Gaussians in d dimensions:
/// (K-1) prior + K(K-1) transitions + K d means + K d(d+1)/2 covariances.
/// Throws mimic::Error (argument) if K < 1 or d < 1, or if the count overflows int.
int hmm_num_parameters(int K, int d);

/// Free parameters of a K-component full-covariance GMM in d dimensions:
/// (K-1) priors + K d means + K d(d+1)/2 covariances.
int gmm_num_parameters(int K, int d);

/// -2 log_likelihood + num_parameters ln(num_samples). num_samples: N, the total number of
/// samples (over all sequences). Throws mimic::Error (argument) if num_samples < 1 or
/// num_parameters < 0.
double bic(double log_likelihood, int num_parameters, int64_t num_samples);

}  // namespace mimic::math
