#include "core/math/gmr_kernels.hpp"

// The baseline builds of the GMR kernels and of the M-step's scatter (scatter_kernel.hpp), and
// the one dispatch between them and their AVX2 builds (gmr_kernels_avx2.cpp).
#define MIMIC_GMR_ISA baseline
#define MIMIC_GMR_LANES 2
#include "core/math/gmr_kernel_loops.hpp"
#include "core/math/scatter_kernel_loops.hpp"
#undef MIMIC_GMR_ISA
#undef MIMIC_GMR_LANES

#include "core/math/gmr_kernels_avx2.hpp"

namespace mimic::math {

bool cpu_has_avx2_fma() noexcept {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

GmrKernels gmr_kernels(std::ptrdiff_t input_dim, std::ptrdiff_t output_dim, bool fixed_size,
                       GmrIsa isa) noexcept {
  if (isa == GmrIsa::best && cpu_has_avx2_fma())
    return avx2::select_kernels(input_dim, output_dim, fixed_size, "avx2+fma");
  return baseline::select_kernels(input_dim, output_dim, fixed_size, "baseline");
}

ScatterKernel weighted_scatter_kernel(GmrIsa isa) noexcept {
  if (isa == GmrIsa::best && cpu_has_avx2_fma()) return &avx2::weighted_scatter;
  return &baseline::weighted_scatter;
}

}  // namespace mimic::math
