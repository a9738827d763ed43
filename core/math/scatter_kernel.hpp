// The M-step's weighted scatter (em_common.hpp, weighted_gaussian), as one kernel:
//
//   S += Σ_n w_n y_n y_nᵀ   (lower triangle),  y_n = x_n - μ_k,  w_n = γ_{n,k}
//
// the M-step's covariance of one state (or GMM component): the largest cost of an EM iteration
// after the E-step. Compiled for the baseline x86-64 and for AVX2 + FMA like the GMR
// kernels (scatter_kernel_loops.hpp, in the translation units of gmr_kernels.hpp), chosen once.
// Eigen's product cannot take the AVX2 build: Eigen is compiled for the baseline in every
// translation unit. Plain C++ without Eigen, for the same reason as gmr_kernels.hpp.
#pragma once

#include <cstddef>

#include "core/math/gmr_kernels.hpp"

namespace mimic::math {

/// The rows of the samples the kernel reads are padded to a multiple of this (its vector loads
/// read whole registers; the padding rows are read but never added to S).
inline constexpr std::ptrdiff_t kScatterRowPadding = 4;

/// The smallest stride a d-dimensional sample may have for the scatter kernel.
constexpr std::ptrdiff_t scatter_stride(std::ptrdiff_t d) noexcept {
  return (d + kScatterRowPadding - 1) / kScatterRowPadding * kScatterRowPadding;
}

/// lower (d x d, column-major; only r >= c is touched) += Σ_n weights[n] y_n y_nᵀ, with sample n
/// at samples + n · stride (d values, then stride - d readable padding), stride >=
/// scatter_stride(d). Allocation-free.
using ScatterKernel = void (*)(const double* samples, std::ptrdiff_t stride, std::ptrdiff_t d,
                               std::ptrdiff_t n, const double* weights, double* lower) noexcept;

/// The kernel for the instruction set isa asks for (AVX2 + FMA where the CPU has them).
ScatterKernel weighted_scatter_kernel(GmrIsa isa = GmrIsa::best) noexcept;

}  // namespace mimic::math
