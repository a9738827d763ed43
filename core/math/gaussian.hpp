// Multivariate Gaussians: the building block of every model in mimic (GMM components,
// HMM states, GMR conditionals, the product of Gaussians of Sec. VI).
//
// `Gaussian` is plain data (mean + covariance). `GaussianDensity` is its evaluated form: the
// lower Cholesky factor L (Σ = L Lᵀ) and the log normaliser, so that log N(x; μ, Σ) costs one
// triangular solve and never inverts Σ. The workspace overload of `log_density` is real-time
// safe (no allocation). Also here: log-sum-exp, covariance ridges scaled to the data, and
// marginals over an index subset.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mimic::math {

/// A Gaussian N(mean, covariance). mean: d, covariance: d x d (symmetric positive definite).
struct Gaussian {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};

/// log N(x; μ, Σ) through the Cholesky factor of Σ.
class GaussianDensity {
 public:
  /// An empty (0-dimensional) density; assign a real one before use.
  GaussianDensity() = default;

  /// mean: d, covariance: d x d. Throws mimic::Error (argument) on size mismatch or an
  /// asymmetric matrix, (numeric) on non-finite entries or a matrix that is not positive
  /// definite; the message names the problem (and the smallest eigenvalue).
  GaussianDensity(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance);
  explicit GaussianDensity(const Gaussian& g) : GaussianDensity(g.mean, g.covariance) {}

  int dim() const noexcept { return static_cast<int>(mean_.size()); }
  const Eigen::VectorXd& mean() const noexcept { return mean_; }
  /// The lower Cholesky factor L of Σ = L Lᵀ (d x d), as a copy.
  Eigen::MatrixXd cholesky_factor() const { return llt_.matrixL(); }
  /// L⁻¹, lower triangular (d x d), formed once: z = L⁻¹ (x - μ) as a product.
  const Eigen::MatrixXd& whitening() const noexcept { return whitening_; }
  /// The factorisation itself, for solves Σ⁻¹ B without forming Σ⁻¹.
  const Eigen::LLT<Eigen::MatrixXd>& llt() const noexcept { return llt_; }
  /// log |Σ| = 2 Σ_k log L_kk.
  double log_determinant() const noexcept { return log_determinant_; }
  /// -1/2 (d log 2π + log |Σ|).
  double log_normalizer() const noexcept { return log_normalizer_; }
  /// log N(μ; μ, Σ), the density's peak (L_max of Eq. (4) is the max of these over states).
  double log_peak() const noexcept { return log_normalizer_; }

  /// log N(x; μ, Σ). x: d; workspace: d (overwritten with L⁻¹(x - μ)). Does not allocate.
  double log_density(const Eigen::Ref<const Eigen::VectorXd>& x,
                     Eigen::Ref<Eigen::VectorXd> workspace) const noexcept;
  /// Convenience overload that allocates its own workspace. x: d.
  double log_density(const Eigen::VectorXd& x) const;
  /// Squared Mahalanobis distance (x - μ)ᵀ Σ⁻¹ (x - μ). x, workspace: d. Does not allocate.
  double mahalanobis_squared(const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::Ref<Eigen::VectorXd> workspace) const noexcept;
  /// log N(x_n; μ, Σ) for every column. data: d x N, out: N (allocates two d x min(N, 4096)
  /// temporaries).
  void log_density_columns(const Eigen::MatrixXd& data, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  Eigen::VectorXd mean_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd whitening_;  ///< L⁻¹
  double log_determinant_ = 0.0;
  double log_normalizer_ = 0.0;
};

/// log Σ_k exp(v_k), shifted by the maximum so that nothing overflows. v: n. Returns -inf for
/// an empty vector or when every entry is -inf, +inf if an entry is +inf, NaN if one is NaN.
/// Does not allocate.
double log_sum_exp(const Eigen::Ref<const Eigen::VectorXd>& v) noexcept;

/// (cov + covᵀ)/2 + diag(ridge). cov: d x d, ridge: d (>= 0). The symmetrisation removes
/// rounding asymmetry left by weighted scatter sums; the ridge keeps the matrix positive definite.
Eigen::MatrixXd regularized(const Eigen::MatrixXd& cov, const Eigen::VectorXd& ridge);
/// (cov + covᵀ)/2 + ridge I.
Eigen::MatrixXd regularized(const Eigen::MatrixXd& cov, double ridge);

/// The ridge to add to covariances estimated from `data` (d x N):
///   relative * (trace(S) / d) + absolute_floor,
/// where S is the biased (1/N) sample covariance of the data, i.e. `relative` times the mean
/// per-dimension variance, plus a floor that keeps constant data positive definite.
/// Throws mimic::Error (argument) for empty data or negative coefficients.
double covariance_ridge(const Eigen::MatrixXd& data, double relative, double absolute_floor);

/// How a relative ridge is scaled to the data (EmOptions::ridge_scale).
enum class RidgeScale {
  /// relative * S_dd + floor on dimension d: invariant to the units of each dimension. Position
  /// and velocity differ in scale by about 1/(movement duration), so a ridge scaled to their
  /// mean variance is, on the position block, many times larger than the position variance.
  per_dimension,
  /// relative * trace(S) / d + floor on every dimension (covariance_ridge).
  mean_variance,
};

/// The diagonal ridge to add to covariances estimated from `data` (d x N), one entry per
/// dimension, scaled as `scale` says. Throws as covariance_ridge does.
Eigen::VectorXd covariance_ridges(const Eigen::MatrixXd& data, double relative,
                                  double absolute_floor, RidgeScale scale);

/// The marginal of g over the listed dimensions (in that order): mean g.mean(dims),
/// covariance g.covariance(dims, dims). Throws mimic::Error (argument) for an index out of range.
Gaussian marginal(const Gaussian& g, const std::vector<int>& dims);

/// The biased (1/N) mean and covariance of the columns of data (d x N), plus diag(ridge).
Gaussian sample_gaussian(const Eigen::MatrixXd& data, const Eigen::VectorXd& ridge);

}  // namespace mimic::math
