// The GMR kernels compiled for AVX2 + FMA (gmr_kernels.hpp). The target is set for the whole
// translation unit before any include, and nothing but the Eigen-free kernel loops is compiled
// here, so no code shared with other translation units is built for AVX2.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MIMIC_GMR_HAVE_AVX2 1
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#else
#pragma GCC target("avx2,fma")
#endif
#endif

#include "core/math/gmr_kernels_avx2.hpp"

#if MIMIC_GMR_HAVE_AVX2
#define MIMIC_GMR_ISA avx2
#define MIMIC_GMR_LANES 4
#include "core/math/gmr_kernel_loops.hpp"
#undef MIMIC_GMR_ISA
#undef MIMIC_GMR_LANES
#if defined(__clang__)
#pragma clang attribute pop
#endif

#else  // no AVX2 build: cpu_has_avx2_fma() is false, this is never called

namespace mimic::math {
namespace avx2 {
GmrKernels select_kernels(std::ptrdiff_t, std::ptrdiff_t, bool, const char*) noexcept { return {}; }
}  // namespace avx2
}  // namespace mimic::math

#endif
