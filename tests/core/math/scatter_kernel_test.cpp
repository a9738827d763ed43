// The M-step's weighted scatter (core/math/scatter_kernel.hpp) equals Y diag(w) Yᵀ written out,
// for both instruction sets, every panel shape and a dimension past two panels of rows; the
// padding rows it reads never reach S, and the upper triangle is left alone.
#include "core/math/scatter_kernel.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <string>

#include "test_support.hpp"

namespace mimic::math {
namespace {

TEST(ScatterKernel, EqualsTheWeightedProductOnTheLowerTriangleForEveryInstructionSetAndSize) {
  std::mt19937_64 rng(170);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const GmrIsa isa : {GmrIsa::baseline, GmrIsa::best}) {
    const ScatterKernel kernel = weighted_scatter_kernel(isa);
    ASSERT_NE(kernel, nullptr);
    for (int d = 1; d <= 37; ++d)
      for (const Eigen::Index n :
           {Eigen::Index{0}, Eigen::Index{1}, Eigen::Index{7}, Eigen::Index{150}}) {
        SCOPED_TRACE("d = " + std::to_string(d) + ", n = " + std::to_string(n) +
                     (isa == GmrIsa::best ? ", best" : ", baseline"));
        const Eigen::Index stride = scatter_stride(d);
        ASSERT_GE(stride, d);
        ASSERT_EQ(stride % kScatterRowPadding, 0);
        // Samples far from the origin (a centred block in a fit is near 0; this is harder).
        const Eigen::MatrixXd Y = 100.0 * testing::random_matrix(d, n, rng);
        Eigen::MatrixXd padded = Eigen::MatrixXd::Constant(stride, n, nan);  // must not be used
        padded.topRows(d) = Y;
        Eigen::VectorXd w(n);
        for (Eigen::Index t = 0; t < n; ++t) w[t] = t % 5 == 3 ? 0.0 : unit(rng);
        // S starts at a known matrix: the kernel adds to it, below the diagonal only.
        const Eigen::MatrixXd start = testing::random_matrix(d, d, rng);
        Eigen::MatrixXd S = start;
        kernel(padded.data(), stride, d, n, w.data(), S.data());
        const Eigen::MatrixXd expected = start + Y * w.asDiagonal() * Y.transpose();
        // Rounding scales with Σ_n w_n |y_r| |y_c| (the sum cancels to far less off the diagonal).
        const Eigen::MatrixXd scale =
            start.cwiseAbs() + Y.cwiseAbs() * w.asDiagonal() * Y.cwiseAbs().transpose();
        for (int c = 0; c < d; ++c)
          for (int r = 0; r < d; ++r) {
            if (r < c) {
              ASSERT_EQ(S(r, c), start(r, c)) << "upper (" << r << ", " << c << ") was written";
              continue;
            }
            ASSERT_NEAR(S(r, c), expected(r, c), 1e-14 * (1.0 + scale(r, c)))
                << "(" << r << ", " << c << ")";
          }
      }
  }
}

}  // namespace
}  // namespace mimic::math
