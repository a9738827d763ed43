// The GMR kernels and the M-step's scatter compiled for AVX2 + FMA (gmr_kernels.hpp,
// scatter_kernel.hpp). Only the Eigen-free kernel loops are compiled for that target, between
// push and pop (the headers are included before it), so no code shared with other translation
// units is built for AVX2 even where a unity build batches this file with others
// (CMakeLists.txt keeps it out of the batches too).
#include "core/math/gmr_kernels_avx2.hpp"

#include "core/math/gmr_kernels.hpp"
#include "core/math/scatter_kernel.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))

#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#endif

#define MIMIC_GMR_ISA avx2
#define MIMIC_GMR_LANES 4
#include "core/math/gmr_kernel_loops.hpp"
#include "core/math/scatter_kernel_loops.hpp"
#undef MIMIC_GMR_ISA
#undef MIMIC_GMR_LANES

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

#else  // no AVX2 build: cpu_has_avx2_fma() is false, so this is never called

namespace mimic::math::avx2 {
GmrKernels select_kernels(std::ptrdiff_t, std::ptrdiff_t, bool, const char*) noexcept { return {}; }
void weighted_scatter(const double*, std::ptrdiff_t, std::ptrdiff_t, std::ptrdiff_t, const double*,
                      double*) noexcept {}
}  // namespace mimic::math::avx2

#endif
