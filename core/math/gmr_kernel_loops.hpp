// The loops of gmr_kernels.hpp, included once per instruction set with MIMIC_GMR_ISA naming the
// namespace they land in (distinct symbols, so the linker never mixes two builds of one loop)
// and MIMIC_GMR_LANES the doubles in one of its vector registers (2 for SSE2, 4 for AVX2).
// Plain loops on raw pointers, no Eigen and no library calls: the compiler vectorises the row
// blocks for the instruction set of the including translation unit.
#if !defined(MIMIC_GMR_ISA) || !defined(MIMIC_GMR_LANES)
#error \
    "define MIMIC_GMR_ISA (the namespace of this build) and MIMIC_GMR_LANES (doubles per register)"
#endif

#include "core/math/gmr_kernels.hpp"

namespace mimic::math::MIMIC_GMR_ISA {

using Index = std::ptrdiff_t;

template <int... Ds>
struct int_list {};

constexpr int kLanes = MIMIC_GMR_LANES;

/// One vector register of doubles, as GCC's and Clang's vector extension.
typedef double Vec __attribute__((vector_size(kLanes * sizeof(double))));

inline Vec load(const double* p) noexcept {
  Vec v;
  __builtin_memcpy(&v, p, sizeof v);  // an unaligned vector load
  return v;
}

inline void store(double* p, Vec v) noexcept { __builtin_memcpy(p, &v, sizeof v); }

/// y[r..r+R) = M[r..r+R, :] x + y0[r..r+R), R = N · kLanes, for every whole block of R rows from
/// r on, the sums held in N vector registers across the columns; returns the first row not done.
/// M: rows x cols, column-major. Di: cols at compile time (0: the run-time cols).
template <int Di, int N>
Index row_blocks(const double* M, Index rows, Index cols, const double* y0, const double* x,
                 double* y, Index r) noexcept {
  constexpr Index R = N * kLanes;
  const Index n = Di > 0 ? Di : cols;
  for (; r + R <= rows; r += R) {
    Vec sum[N];
    for (int k = 0; k < N; ++k) sum[k] = load(y0 + r + k * kLanes);
    for (Index c = 0; c < n; ++c) {
      const double* column = M + c * rows + r;
      for (int k = 0; k < N; ++k) sum[k] += x[c] * load(column + k * kLanes);
    }
    for (int k = 0; k < N; ++k) store(y + r + k * kLanes, sum[k]);
  }
  return r;
}

/// y = M x + y0 down the stacked rows: blocks of 8 rows, then of one register, then one row at
/// a time.
template <int Di>
void stacked_product(const double* M, Index rows, Index cols, const double* y0, const double* x,
                     double* y) noexcept {
  Index r = row_blocks<Di, 8 / kLanes>(M, rows, cols, y0, x, y, 0);
  r = row_blocks<Di, 1>(M, rows, cols, y0, x, y, r);
  const Index n = Di > 0 ? Di : cols;
  for (; r < rows; ++r) {
    double sum = y0[r];
    for (Index c = 0; c < n; ++c) sum += x[c] * M[c * rows + r];
    y[r] = sum;
  }
}

/// Di: the input dimension (= the output dimension when fixed), 0 for the dynamic size.
template <int Di>
struct Kernel {
  // log b_k = n_k - ½ ||W_k x + c_k||², for every k.
  static void log_densities(const GmrFactorView& f, const double* input, double* log_b,
                            double* z) noexcept {
    const Index di = Di > 0 ? Di : f.input_dim;
    stacked_product<Di>(f.whitening, f.components * di, di, f.whitened_means, input, z);
    for (Index k = 0; k < f.components; ++k) {
      double r2 = 0.0;
      for (Index r = 0; r < di; ++r) r2 += z[k * di + r] * z[k * di + r];
      log_b[k] = f.log_normalizers[k] - 0.5 * r2;
    }
  }

  // m_k = A_k x + b_k for every k, out = Σ_k h_k m_k: Eq. (2).
  static void mix(const GmrFactorView& f, const double* input, const double* weights, double* out,
                  double* m) noexcept {
    const Index di = Di > 0 ? Di : f.input_dim, dout = Di > 0 ? Di : f.output_dim;
    stacked_product<Di>(f.gains, f.components * dout, di, f.offsets, input, m);
    for (Index r = 0; r < dout; ++r) out[r] = 0.0;
    for (Index k = 0; k < f.components; ++k) {
      const double h = weights[k];
      if (h == 0.0) continue;
      for (Index r = 0; r < dout; ++r) out[r] += h * m[k * dout + r];
    }
  }
};

template <int D>
GmrKernels kernels(const char* isa) noexcept {
  return {&Kernel<D>::log_densities, &Kernel<D>::mix, D, isa};
}

/// The fixed-size kernels of dimension dim if it is in the list, else the dynamic ones.
template <int... Ds>
GmrKernels kernels_of_size(Index dim, const char* isa, int_list<Ds...>) noexcept {
  GmrKernels chosen = kernels<0>(isa);
  ((dim == Ds ? (void)(chosen = kernels<Ds>(isa)) : (void)0), ...);
  return chosen;
}

/// This build's kernels for a split (gmr_kernels() of gmr_kernels.hpp, for one instruction set).
GmrKernels select_kernels(Index input_dim, Index output_dim, bool fixed_size,
                          const char* isa) noexcept {
  static_assert(kMaxFixedGmrDim == 8, "the list below is 1..kMaxFixedGmrDim");
  if (!fixed_size || input_dim != output_dim) return kernels<0>(isa);
  return kernels_of_size(input_dim, isa, int_list<1, 2, 3, 4, 5, 6, 7, 8>{});
}

}  // namespace mimic::math::MIMIC_GMR_ISA
