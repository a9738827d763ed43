#include "core/math/gmr_kernels.hpp"

#include <utility>

#include "core/math/gmr.hpp"

namespace mimic::math {
namespace {

/// y[r..r+B) = M[r..r+B, :] x + y0[r..r+B) for every whole block of B rows from r on, the B
/// sums held in registers across the columns; returns the first row not done.
template <int Di, int B>
Eigen::Index row_blocks(const Eigen::MatrixXd& M, const Eigen::VectorXd& y0, const double* x,
                        double* y, Eigen::Index r) noexcept {
  const Eigen::Index cols = Di == Eigen::Dynamic ? M.cols() : Di;
  for (; r + B <= M.rows(); r += B) {
    Eigen::Matrix<double, B, 1> sum = y0.segment<B>(r);
    for (Eigen::Index c = 0; c < cols; ++c) sum += x[c] * M.col(c).segment<B>(r);
    Eigen::Map<Eigen::Matrix<double, B, 1>>(y + r) = sum;
  }
  return r;
}

/// y = M x + y0 down the stacked rows of M (rows x Di): blocks of 8 rows, then of 2, then one.
template <int Di>
void stacked_product(const Eigen::MatrixXd& M, const Eigen::VectorXd& y0, const double* x,
                     double* y) noexcept {
  Eigen::Index r = row_blocks<Di, 8>(M, y0, x, y, 0);
  r = row_blocks<Di, 2>(M, y0, x, y, r);
  row_blocks<Di, 1>(M, y0, x, y, r);
}

/// Di: the input dimension (= the output dimension when fixed), or Eigen::Dynamic.
template <int Di>
struct Kernel {
  // log b_k = n_k - ½ ||W_k x + c_k||², for every k.
  static void log_densities(const GmrFactors& f, const double* input, double* log_b,
                            GmrWorkspace& ws) noexcept {
    double* z = ws.whitened.data();
    stacked_product<Di>(f.whitening, f.whitened_means, input, z);
    const Eigen::Index di = f.input_dim;
    for (Eigen::Index k = 0; k < f.components; ++k) {
      double r2 = 0.0;
      for (Eigen::Index r = 0; r < (Di == Eigen::Dynamic ? di : Di); ++r)
        r2 += z[k * di + r] * z[k * di + r];
      log_b[k] = f.log_normalizers[k] - 0.5 * r2;
    }
  }

  // m_k = A_k x + b_k for every k, out = Σ_k h_k m_k: Eq. (2).
  static void mix(const GmrFactors& f, const double* input, const double* weights, double* out,
                  GmrWorkspace& ws) noexcept {
    double* m = ws.conditional_means.data();  // output_dim x K, column-major: the stacked m
    stacked_product<Di>(f.gains, f.offsets, input, m);
    const Eigen::Index dout = Di == Eigen::Dynamic ? f.output_dim : Di;
    Eigen::Map<Eigen::Matrix<double, Di, 1>> mean(out, dout);
    mean.setZero();
    for (Eigen::Index k = 0; k < f.components; ++k)
      if (weights[k] != 0.0)
        mean += weights[k] * Eigen::Map<const Eigen::Matrix<double, Di, 1>>(m + k * dout, dout);
  }
};

template <int D>
GmrKernels kernels() noexcept {
  return {&Kernel<D>::log_densities, &Kernel<D>::mix, D == Eigen::Dynamic ? 0 : D};
}

// The fixed-size kernels of dimension dim if one of 1..kMaxFixedGmrDim, else the dynamic ones.
template <int... Ds>
GmrKernels kernels_of_size(Eigen::Index dim, std::integer_sequence<int, Ds...>) noexcept {
  GmrKernels chosen = kernels<Eigen::Dynamic>();
  ((dim == Ds + 1 ? (void)(chosen = kernels<Ds + 1>()) : (void)0), ...);
  return chosen;
}

}  // namespace

GmrKernels gmr_kernels(Eigen::Index input_dim, Eigen::Index output_dim, bool fixed_size) noexcept {
  if (!fixed_size || input_dim != output_dim) return kernels<Eigen::Dynamic>();
  return kernels_of_size(input_dim, std::make_integer_sequence<int, kMaxFixedGmrDim>{});
}

}  // namespace mimic::math
