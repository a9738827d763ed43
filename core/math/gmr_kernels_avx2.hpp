// The AVX2 + FMA build of the GMR kernels and the scatter (gmr_kernels_avx2.cpp), and whether this
// CPU runs it.
#pragma once

#include <cstddef>

#include "core/math/gmr_kernels.hpp"

namespace mimic::math {

/// Whether the CPU has AVX2 and FMA (and the AVX2 build exists: x86-64 with GCC or Clang).
bool cpu_has_avx2_fma() noexcept;

namespace avx2 {
/// select_kernels of gmr_kernel_loops.hpp, compiled for AVX2 + FMA. Call only where
/// cpu_has_avx2_fma().
GmrKernels select_kernels(std::ptrdiff_t input_dim, std::ptrdiff_t output_dim, bool fixed_size,
                          const char* isa) noexcept;
/// The ScatterKernel of scatter_kernel_loops.hpp, compiled for AVX2 + FMA. Call only where
/// cpu_has_avx2_fma().
void weighted_scatter(const double* samples, std::ptrdiff_t stride, std::ptrdiff_t d,
                      std::ptrdiff_t n, const double* weights, double* lower) noexcept;
}  // namespace avx2

}  // namespace mimic::math
