// Gaussian mixture models fitted by EM: the spatial encoding behind the GMR weights
// h_i ∝ π_i N(x; μ_i^x, Σ_i^x) (Sec. II-A) and the TGMR baseline (Sec. III-B).
//
// The EM runs in log space: responsibilities come from log π_k + log N(x_n; μ_k, Σ_k)
// normalised with log-sum-exp, densities go through Cholesky factors, and a ridge scaled to
// the data (covariance_ridge) is added to every covariance at every M-step.
//
// Empty components: a component whose soft count Σ_n r_kn falls below detail::kMinStateMass
// is re-seeded at the worst-explained sample (lowest log p(x_n) under the current mixture; a
// different sample for each re-seeded component) with the pooled covariance of all the data
// (+ ridge) and a soft count of one sample. A re-seed can lower the log-likelihood, so the
// convergence test is skipped on that iteration.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/math/em_options.hpp"
#include "core/math/gaussian.hpp"

namespace mimic::math {

struct Gmm {
  Eigen::VectorXd priors;            ///< π: K, sums to 1
  std::vector<Gaussian> components;  ///< K Gaussians over d dimensions
};

/// EM fit of a K-component full-covariance GMM (K = options.num_states). data: d x N.
/// Init::kmeans: k-means++ (options.seed) then Lloyd, priors = cluster fractions;
/// Init::kbins: data taken as one sequence cut into K time segments, priors 1/K.
/// Throws mimic::Error: (argument) for bad options or N < K, (numeric) for NaN/inf data or if the
/// log-likelihood or a parameter becomes non-finite.
std::pair<Gmm, FitReport> fit_gmm(const Eigen::MatrixXd& data, const EmOptions& options);

/// Posterior responsibilities r_kn = π_k N(x_n; k) / Σ_j π_j N(x_n; j). data: d x N; K x N.
Eigen::MatrixXd responsibilities(const Gmm& gmm, const Eigen::MatrixXd& data);

/// Σ_n log Σ_k π_k N(x_n; μ_k, Σ_k). data: d x N.
double log_likelihood(const Gmm& gmm, const Eigen::MatrixXd& data);

/// Throws mimic::Error (argument) unless priors and components agree in size, priors are
/// finite and >= 0 and every component is a d-dimensional Gaussian.
void validate(const Gmm& gmm);

}  // namespace mimic::math
