// The two inner loops of GMR's real-time step (gmr.hpp), over factors precomputed per component
// and stacked into one matrix each, so that each loop is one matrix-vector product:
//
//   z     = W x + c,   W = [W_1; ...; W_K], W_k = L_k⁻¹ (Σ_k^ii = L_k L_kᵀ), c_k = -W_k μ_k^i
//   log b_k = n_k - ½ ||z_k||² = log N(x; μ_k^i, Σ_k^ii)
//   m     = G x + b,   G = [A_1; ...; A_K], b_k = μ_k^o - A_k μ_k^i      Eq. (2), K systems at once
//
// W_k, the inverse of the Cholesky factor, is formed once, so the step multiplies where
// GaussianDensity solves. Both products run down the K·d stacked rows, which vectorises for any
// d (a 7 x 7 block alone would not). Taking W_k μ_k and A_k μ_k apart from x (Eq. (2) rather
// than Eq. (1)) costs about ε |μ| / σ in z near a centre (1e-13 for centres 1000 σ from the
// origin): nothing a control step can see.
//
// Fixed-size kernels exist for the common dimensions (inputs = outputs = 1..8: planar,
// Cartesian, 6-D poses, 7-joint arms); every other split runs the dynamic-size kernel, the same
// template. gmr_kernels() chooses once, at construction: no branch or virtual call per dimension
// in the step. Nothing here allocates.
#pragma once

#include <Eigen/Core>

namespace mimic::math {

struct GmrWorkspace;

/// The per-component factors, stacked so that each component's block is contiguous.
struct GmrFactors {
  Eigen::Index components = 0, input_dim = 0, output_dim = 0;
  Eigen::MatrixXd whitening;        ///< (K · input_dim) x input_dim, W_k = L_k⁻¹ stacked
  Eigen::VectorXd whitened_means;   ///< K · input_dim, c_k = -W_k μ_k^i
  Eigen::VectorXd log_normalizers;  ///< K, n_k = -½ (d log 2π + log |Σ_k^ii|)
  Eigen::MatrixXd gains;            ///< (K · output_dim) x input_dim, A_k stacked
  Eigen::VectorXd offsets;          ///< K · output_dim, b_k
};

/// The kernels chosen for one split of the dimensions.
struct GmrKernels {
  /// log_b (K) for one input (input_dim). ws.whitened (K · input_dim) is scratch.
  void (*log_densities)(const GmrFactors& f, const double* input, double* log_b,
                        GmrWorkspace& ws) noexcept = nullptr;
  /// ws.conditional_means.col(k) = m_k for every k, and out = Σ_k weights[k] m_k over the k
  /// with weights[k] != 0 (output_dim).
  void (*mix)(const GmrFactors& f, const double* input, const double* weights, double* out,
              GmrWorkspace& ws) noexcept = nullptr;
  /// The compile-time input dimension of the chosen kernels, 0 for the dynamic ones.
  int fixed_dim = 0;
};

/// The fixed-size kernels for input_dim = output_dim = 1..8 unless fixed_size is false; the
/// dynamic-size ones otherwise.
GmrKernels gmr_kernels(Eigen::Index input_dim, Eigen::Index output_dim, bool fixed_size) noexcept;

/// The largest input dimension with fixed-size kernels (they exist for 1..kMaxFixedGmrDim).
inline constexpr int kMaxFixedGmrDim = 8;

}  // namespace mimic::math
