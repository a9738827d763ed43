// log N(x; μ_k, Σ_k) of K Gaussians at once, through the stacked kernels of gmr_kernels.hpp:
// one product z = W x + c per point with W = [L_1⁻¹; ...; L_K⁻¹] (Σ_k = L_k L_kᵀ) and
// c_k = -L_k⁻¹ μ_k, then log b_k = n_k - ½ ||z_k||². The E-steps of EM (HMM, GMM) and GMR's
// step share it. The kernels vectorise down the K·d stacked rows and run on AVX2 + FMA where the
// CPU has them, where a per-state matrix product is held to SSE2 by the build's Eigen.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/math/gaussian.hpp"
#include "core/math/gmr_kernels.hpp"

namespace mimic::math {

class StackedDensities {
 public:
  StackedDensities() = default;
  /// densities: K >= 1 of one dimension d. Throws mimic::Error (argument) otherwise.
  explicit StackedDensities(const std::vector<GaussianDensity>& densities,
                            bool fixed_size_kernels = true, GmrIsa isa = GmrIsa::best);

  /// out (K x N, resized) = log N(data_n; μ_k, Σ_k) for every column of data (d x N).
  void log_densities(const Eigen::MatrixXd& data, Eigen::MatrixXd& out) const;

  int num_components() const noexcept { return static_cast<int>(log_normalizers_.size()); }
  int dim() const noexcept { return static_cast<int>(whitening_.cols()); }
  const GmrKernels& kernels() const noexcept { return kernels_; }
  /// The factors as the kernels read them (the gains and offsets left null).
  GmrFactorView view() const noexcept;

 private:
  Eigen::MatrixXd whitening_;        ///< (K · d) x d, L_k⁻¹ stacked
  Eigen::VectorXd whitened_means_;   ///< K · d, c_k = -L_k⁻¹ μ_k
  Eigen::VectorXd log_normalizers_;  ///< K
  GmrKernels kernels_;
};

}  // namespace mimic::math
