// The step's GMR kernels (core/math/gmr_kernels.hpp): the fixed-size ones equal the dynamic-size
// ones for every dimension they are dispatched for, and both equal GMR written out (Eq. (1)
// with each component's density solved through its Cholesky factor).
#include "core/math/gmr_kernels.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "core/math/gmr.hpp"
#include "core/math/gmr_kernels_avx2.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

std::vector<int> dims(int from, int count) {
  std::vector<int> v(static_cast<std::size_t>(count));
  std::iota(v.begin(), v.end(), from);
  return v;
}

/// K random components over [x; ẋ] (2d dimensions), centres up to `offset` from the origin.
std::vector<Gaussian> random_states(int K, int d, double offset, std::mt19937_64& rng) {
  std::vector<Gaussian> states;
  for (int k = 0; k < K; ++k)
    states.push_back(
        {offset * testing::random_matrix(2 * d, 1, rng), testing::random_spd(2 * d, rng, 0.05)});
  return states;
}

/// Relative closeness, |a - b| <= tol (1 + |b|), elementwise.
::testing::AssertionResult close(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double tol) {
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!(std::abs(a[i] - b[i]) <= tol * (1.0 + std::abs(b[i]))))
      return ::testing::AssertionFailure()
             << "entry " << i << ": " << a[i] << " vs " << b[i] << " (tolerance " << tol << ")";
  return ::testing::AssertionSuccess();
}

struct Step {
  Eigen::VectorXd log_b, mean;
  Eigen::MatrixXd conditional_means;
};

Step step(const Gmr& gmr, const Eigen::VectorXd& x, const Eigen::VectorXd& h) {
  auto ws = gmr.make_workspace();
  Step s{Eigen::VectorXd(gmr.num_components()), Eigen::VectorXd(gmr.output_dim()), {}};
  gmr.input_log_densities(x, s.log_b, ws);
  gmr.predict(x, h, s.mean, nullptr, ws);
  s.conditional_means = ws.conditional_means;
  return s;
}

TEST(GmrKernels, FixedSizeKernelsEqualTheDynamicOnesForEveryDispatchedDimension) {
  std::mt19937_64 rng(130);
  for (int d = 1; d <= kMaxFixedGmrDim; ++d)
    for (const int K : {1, 3, 4, 10})
      for (const double offset : {1.0, 1000.0}) {
        SCOPED_TRACE("d = " + std::to_string(d) + ", K = " + std::to_string(K) +
                     ", centres within " + std::to_string(offset));
        const auto states = random_states(K, d, offset, rng);
        // The reference: dynamic size, baseline instruction set.
        const Gmr dynamic(states, dims(0, d), dims(d, d),
                          {.fixed_size_kernels = false, .isa = GmrIsa::baseline});
        const Gmr fixed(states, dims(0, d), dims(d, d), {.isa = GmrIsa::baseline});
        const Gmr best(states, dims(0, d), dims(d, d));  // fixed size, AVX2 + FMA where present
        const Gmr best_dynamic(states, dims(0, d), dims(d, d), {.fixed_size_kernels = false});
        ASSERT_EQ(fixed.kernel_dim(), d);
        ASSERT_EQ(best.kernel_dim(), d);
        ASSERT_EQ(dynamic.kernel_dim(), 0);
        ASSERT_EQ(best_dynamic.kernel_dim(), 0);
        ASSERT_STREQ(best.kernel_isa(), cpu_has_avx2_fma() ? "avx2+fma" : "baseline");
        for (int trial = 0; trial < 20; ++trial) {
          // Near a centre, and far from all (log densities in the thousands).
          const Eigen::VectorXd x = states[static_cast<std::size_t>(trial % K)].mean.head(d) +
                                    (trial < 10 ? 0.3 : 30.0) * testing::random_matrix(d, 1, rng);
          Eigen::VectorXd h = testing::random_matrix(K, 1, rng).cwiseAbs();
          if (K > 1 && trial % 3 == 0) h(trial % K) = 0.0;  // a component skipped
          h /= h.sum();
          const Step a = step(fixed, x, h), b = step(dynamic, x, h);
          EXPECT_TRUE(close(a.log_b, b.log_b, 1e-13));
          EXPECT_TRUE(close(a.mean, b.mean, 1e-13));
          EXPECT_TRUE(close(a.conditional_means.reshaped(), b.conditional_means.reshaped(), 1e-13));
          // The AVX2 build, fixed and dynamic: FMA rounds once where SSE2 rounds twice, so the
          // two instruction sets agree to rounding of the stacked products (|W x| ~ |μ| / σ).
          for (const Gmr* other : {&best, &best_dynamic}) {
            const Step c = step(*other, x, h);
            EXPECT_TRUE(close(c.log_b, b.log_b, 1e-11 * offset));
            EXPECT_TRUE(close(c.mean, b.mean, 1e-11 * offset));
          }
          // Both are GMR as written: N(x; μ_k^i, Σ_k^ii) by a triangular solve, Eq. (1).
          Eigen::VectorXd log_b(K), mean = Eigen::VectorXd::Zero(d), ws(d);
          for (int k = 0; k < K; ++k) {
            const auto& g = states[static_cast<std::size_t>(k)];
            log_b(k) = fixed.input_density(k).log_density(x, ws);
            const Eigen::VectorXd m =
                g.mean.tail(d) +
                g.covariance.bottomLeftCorner(d, d) *
                    g.covariance.topLeftCorner(d, d).llt().solve(x - g.mean.head(d));
            mean += h(k) * m;
          }
          EXPECT_TRUE(close(a.log_b, log_b, 1e-9));
          EXPECT_TRUE(close(a.mean, mean, 1e-9 * offset));
        }
      }
}

TEST(GmrKernels, OtherSplitsRunTheDynamicKernels) {
  std::mt19937_64 rng(131);
  const int big = kMaxFixedGmrDim + 1;
  const auto states = random_states(3, big, 1.0, rng);
  EXPECT_EQ(Gmr(states, dims(0, big), dims(big, big)).kernel_dim(), 0);  // above the table
  const Gmr uneven(states, dims(0, 2), dims(2, 5));  // 2 inputs, 5 outputs (TGMR-like)
  EXPECT_EQ(uneven.kernel_dim(), 0);
  const Eigen::VectorXd x = testing::random_matrix(2, 1, rng);
  const Eigen::VectorXd h = Eigen::VectorXd::Constant(3, 1.0 / 3);
  const Step s = step(uneven, x, h);
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(5);
  for (int k = 0; k < 3; ++k) mean += h(k) * (uneven.A(k) * x + uneven.b(k));
  EXPECT_TRUE(close(s.mean, mean, 1e-12));
}

}  // namespace
}  // namespace mimic::math
