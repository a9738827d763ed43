// Pieces shared by the GMM and HMM EM fits: option and data validation, weighted Gaussian
// estimates (the M-step), initial Gaussians from k-means labels, the convergence test.
// Internal to core/math (namespace detail); other modules should not need it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/math/em_options.hpp"
#include "core/math/gaussian.hpp"

namespace mimic::math::detail {

/// A state whose total responsibility (soft sample count) falls below this is "empty".
inline constexpr double kMinStateMass = 1e-6;

/// Throws mimic::Error (argument) naming the bad option, prefixed by `who`.
void validate_em_options(const EmOptions& options, const std::string& who);

/// Throws mimic::Error: (argument) if data is empty, (numeric) naming the first non-finite
/// sample. data: d x N; `what` names the matrix in the message ("data", "sequence 2").
void check_finite_data(const Eigen::MatrixXd& data, const std::string& who,
                       const std::string& what);

/// Responsibility-weighted mean and covariance plus diag(ridge) (the M-step of EM).
/// data: d x N, weights: N (>= 0), weight_sum = Σ weights (> 0).
Gaussian weighted_gaussian(const Eigen::MatrixXd& data,
                           const Eigen::Ref<const Eigen::VectorXd>& weights, double weight_sum,
                           const Eigen::VectorXd& ridge);

/// Σ ← Σ + amount · diag(Σ), amount >= 0 (EmOptions::state_regularization): a ridge scaled to
/// each Gaussian's own variances, which shrinks every correlation by 1 / (1 + amount). A
/// direction in which the Gaussian's data hardly spread (across a state's stretch of path) is
/// damped, while one along which they do keeps its regression: on [x, ẋ] the state's
/// A_i = Σ^ẋx (Σ^x)⁻¹ keeps its poles where the data define them. Invariant to the units of
/// each dimension and to the state's size, unlike a ridge scaled to all the data.
void shrink_to_diagonal(Gaussian& g, double amount);

/// One Gaussian per label (labels in [0, K)): sample mean and covariance plus diag(ridge). A
/// cluster with fewer than 2 members gets its member as mean and the pooled covariance.
std::vector<Gaussian> gaussians_from_labels(const Eigen::MatrixXd& data,
                                            const std::vector<int>& labels, int K,
                                            const Gaussian& pooled, const Eigen::VectorXd& ridge);

/// (current - previous) / |previous|, or the absolute gain if previous == 0.
double relative_gain(double previous, double current) noexcept;

/// GaussianDensity of every Gaussian; rethrows a failure as "<who>: state k: <reason>".
std::vector<GaussianDensity> make_densities(const std::vector<Gaussian>& gaussians,
                                            const std::string& who);

/// Throws mimic::Error (numeric) if a parameter of the Gaussian is not finite.
void check_finite_gaussian(const Gaussian& g, const std::string& who, int state);

}  // namespace mimic::math::detail
