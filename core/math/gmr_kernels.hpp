// The two inner loops of GMR's real-time step (gmr.hpp), over factors precomputed per component
// and stacked into one matrix each, so that each loop is one matrix-vector product:
//
//   z     = W x + c,   W = [W_1; ...; W_K], W_k = L_k⁻¹ (Σ_k^ii = L_k L_kᵀ), c_k = -W_k μ_k^i
//   log b_k = n_k - ½ ||z_k||² = log N(x; μ_k^i, Σ_k^ii)
//   m     = G x + b,   G = [A_1; ...; A_K], b_k = μ_k^o - A_k μ_k^i      Eq. (2), K systems at once
//
// W_k, the inverse of the Cholesky factor, is formed once, so the step multiplies where
// GaussianDensity solves. Both products run down the K·d stacked rows, blocks of rows held in
// registers across the columns, which vectorises for any d (a 7 x 7 block alone would not).
// Taking W_k μ_k and A_k μ_k apart from x (Eq. (2) rather than Eq. (1)) costs about ε |μ| / σ in
// z near a centre (1e-13 for centres 1000 σ from the origin): nothing a control step can see.
//
// One dispatch, at construction (gmr_kernels()), chooses
//   - the size: fixed-size kernels for the common dimensions (inputs = outputs = 1..8: planar,
//     Cartesian, 6-D poses, 7-joint arms), the dynamic-size one (the same template) otherwise;
//   - the instruction set: the loops are compiled twice (gmr_kernel_loops.hpp), for the
//     baseline x86-64 (SSE2) and for AVX2 + FMA (gmr_kernels_avx2.cpp), and the second runs
//     where the CPU has both.
// No branch or virtual call per dimension in the step. Nothing here allocates. This header is
// plain C++ without Eigen: the AVX2 translation unit must not instantiate code shared with the
// others (an inline function compiled for AVX2 could be picked by the linker for all of them).
#pragma once

#include <cstddef>

namespace mimic::math {

/// The stacked factors of one split, as the kernels read them (column-major, contiguous).
struct GmrFactorView {
  std::ptrdiff_t components, input_dim, output_dim;
  const double* whitening;        ///< (K · input_dim) x input_dim, W_k = L_k⁻¹ stacked
  const double* whitened_means;   ///< K · input_dim, c_k = -W_k μ_k^i
  const double* log_normalizers;  ///< K, n_k = -½ (d log 2π + log |Σ_k^ii|)
  const double* gains;            ///< (K · output_dim) x input_dim, A_k stacked
  const double* offsets;          ///< K · output_dim, b_k
};

/// The kernels chosen for one split of the dimensions.
struct GmrKernels {
  /// log_b (K) for one input (input_dim). whitened (K · input_dim) is scratch.
  void (*log_densities)(const GmrFactorView& f, const double* input, double* log_b,
                        double* whitened) noexcept = nullptr;
  /// conditional_means (output_dim x K) = m_k for every k, and out (output_dim) =
  /// Σ_k weights[k] m_k over the k with weights[k] != 0.
  void (*mix)(const GmrFactorView& f, const double* input, const double* weights, double* out,
              double* conditional_means) noexcept = nullptr;
  int fixed_dim = 0;             ///< the compile-time input dimension, 0: dynamic size
  const char* isa = "baseline";  ///< the instruction set: "baseline" or "avx2+fma"
};

/// The largest input dimension with fixed-size kernels (they exist for 1..kMaxFixedGmrDim).
inline constexpr int kMaxFixedGmrDim = 8;

enum class GmrIsa {
  best,      ///< AVX2 + FMA where the CPU has them, else the baseline
  baseline,  ///< the baseline kernels everywhere (the reference the others are tested against)
};

/// The fixed-size kernels for input_dim = output_dim = 1..8 unless fixed_size is false, the
/// dynamic-size ones otherwise; for the instruction set isa asks for.
GmrKernels gmr_kernels(std::ptrdiff_t input_dim, std::ptrdiff_t output_dim, bool fixed_size,
                       GmrIsa isa = GmrIsa::best) noexcept;

}  // namespace mimic::math
