// The loop of scatter_kernel.hpp, included once per instruction set beside gmr_kernel_loops.hpp
// (MIMIC_GMR_ISA names the namespace, MIMIC_GMR_LANES the doubles in a vector register).
#if !defined(MIMIC_GMR_ISA) || !defined(MIMIC_GMR_LANES)
#error \
    "define MIMIC_GMR_ISA (the namespace of this build) and MIMIC_GMR_LANES (doubles per register)"
#endif

#include "core/math/scatter_kernel.hpp"

namespace mimic::math::MIMIC_GMR_ISA {

namespace scatter {

using Index = std::ptrdiff_t;
constexpr int kLanes = MIMIC_GMR_LANES;
constexpr Index kChunk = 4;  ///< row registers per panel: C · kChunk sums stay in registers
typedef double Vec __attribute__((vector_size(kLanes * sizeof(double))));

inline Vec load(const double* p) noexcept {
  Vec v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

/// Columns c0..c0+C of S, rows r0..r0 + R · kLanes (those with r >= c and r < d are added):
/// the C · R sums held in registers across all n samples, each sample's rows loaded once.
template <int C, int R>
void panel(const double* Y, Index stride, Index d, Index n, const double* w, Index c0, Index r0,
           double* S) noexcept {
  Vec sum[C][R];
  for (int j = 0; j < C; ++j)
    for (int b = 0; b < R; ++b) sum[j][b] = Vec{};
  for (Index t = 0; t < n; ++t) {
    const double* y = Y + t * stride;
    Vec v[R];
    for (int b = 0; b < R; ++b) v[b] = load(y + r0 + b * kLanes);
    for (int j = 0; j < C; ++j) {
      const double a = w[t] * y[c0 + j];  // w_n y_n(c)
      for (int b = 0; b < R; ++b) sum[j][b] += a * v[b];
    }
  }
  for (int j = 0; j < C; ++j) {
    double rows[R * kLanes];
    for (int b = 0; b < R; ++b) __builtin_memcpy(rows + b * kLanes, &sum[j][b], sizeof(Vec));
    const Index c = c0 + j, first = r0 > c ? r0 : c,
                end = r0 + R * kLanes < d ? r0 + R * kLanes : d;
    for (Index r = first; r < end; ++r) S[c * d + r] += rows[r - r0];
  }
}

template <int C>
void panel_of(Index blocks, const double* Y, Index stride, Index d, Index n, const double* w,
              Index c0, Index r0, double* S) noexcept {
  static_assert(kChunk == 4, "the cases below are 1..kChunk");
  switch (blocks) {
    case 1:
      return panel<C, 1>(Y, stride, d, n, w, c0, r0, S);
    case 2:
      return panel<C, 2>(Y, stride, d, n, w, c0, r0, S);
    case 3:
      return panel<C, 3>(Y, stride, d, n, w, c0, r0, S);
    default:
      return panel<C, 4>(Y, stride, d, n, w, c0, r0, S);
  }
}

}  // namespace scatter

/// ScatterKernel of scatter_kernel.hpp: two columns of S at a time, the rows from the register
/// holding the diagonal down, in panels of up to kChunk registers.
void weighted_scatter(const double* Y, std::ptrdiff_t stride, std::ptrdiff_t d, std::ptrdiff_t n,
                      const double* w, double* S) noexcept {
  using scatter::Index, scatter::kLanes, scatter::kChunk;
  for (Index c = 0; c < d; c += 2) {
    for (Index r0 = c / kLanes * kLanes; r0 < d; r0 += kChunk * kLanes) {
      const Index left = (d - r0 + kLanes - 1) / kLanes;  // registers down to row d
      const Index blocks = left < kChunk ? left : kChunk;
      if (c + 1 < d)
        scatter::panel_of<2>(blocks, Y, stride, d, n, w, c, r0, S);
      else
        scatter::panel_of<1>(blocks, Y, stride, d, n, w, c, r0, S);
    }
  }
}

}  // namespace mimic::math::MIMIC_GMR_ISA
