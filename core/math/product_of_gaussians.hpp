// Product of Gaussians (Sec. VI): fuses the targets that the models of several landmarks
// propose for the same quantity,
//
//   Σ = (Σ_n Σ_n⁻¹)⁻¹,   μ = Σ Σ_n Σ_n⁻¹ μ_n,
//
// in information form, every inverse taken through a Cholesky solve. The free function is the
// offline convenience; GaussianProduct does the same with preallocated storage for the
// real-time loop.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "core/math/gaussian.hpp"

namespace mimic::math {

/// The (renormalised) product of the factors, all of one dimension d. Throws mimic::Error:
/// (argument) for no factors or mismatched sizes, (numeric) for a covariance that is not
/// positive definite (naming the factor).
Gaussian product_of_gaussians(const std::vector<Gaussian>& factors);

/// Allocation-free accumulation of a product of d-dimensional Gaussians.
///   product.clear(); product.add(mu_1, S_1); ...; product.finish(mean, cov);
class GaussianProduct {
 public:
  /// dim: d. Allocates all storage.
  explicit GaussianProduct(int dim);

  /// Forget the factors added so far. No allocation.
  void clear() noexcept;
  /// Add a factor. mean: d, covariance: d x d. Returns false (and adds nothing) if the
  /// covariance is not positive definite. No allocation.
  bool add(const Eigen::Ref<const Eigen::VectorXd>& mean,
           const Eigen::Ref<const Eigen::MatrixXd>& covariance) noexcept;
  /// Write the product. mean: d, covariance: d x d. Returns false if no factor was added or the
  /// summed precision is not positive definite (outputs untouched). No allocation.
  bool finish(Eigen::Ref<Eigen::VectorXd> mean, Eigen::Ref<Eigen::MatrixXd> covariance) noexcept;

  int dim() const noexcept { return static_cast<int>(information_.size()); }
  int num_factors() const noexcept { return num_factors_; }

 private:
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd precision_;       ///< Σ_n Σ_n⁻¹
  Eigen::VectorXd information_;     ///< Σ_n Σ_n⁻¹ μ_n
  Eigen::MatrixXd scratch_matrix_;  ///< d x d
  Eigen::VectorXd scratch_vector_;  ///< d
  int num_factors_ = 0;
};

}  // namespace mimic::math
