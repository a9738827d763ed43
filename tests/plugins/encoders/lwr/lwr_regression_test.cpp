// The local regression inside the lwr plugin (compiled into this binary, as the arms' tests do
// with their simulation): the bandwidth fit's analytic Jacobian against finite differences.
#include "lwr_regression.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

/// 2 demonstrations of a curved 3-D field ẋ = f(x), scattered positions.
mimic::lwr::LwrModel curved_field() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  mimic::lwr::LwrModel m;
  m.dim = 3;
  const int N = 240;
  m.positions.resize(3, N);
  m.velocities.resize(3, N);
  for (int n = 0; n < N; ++n) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    m.positions.col(n) = x;
    m.velocities.col(n) << std::sin(2 * x(1)) - x(0), x(0) * x(2), std::cos(x(0) + x(1)) - x(2);
  }
  m.demo_first = {0, N / 2, N};
  m.bandwidth = Eigen::Vector3d(0.3, 0.5, 0.4);
  return m;
}

}  // namespace

// ∂ẋ̂/∂log h_d (velocity_width_gradient) against central differences in log h, at queries held
// out by demonstration as in the fit. Without the ridge the derivative is exact; the default
// ridge (1e-6) adds the rescaling of the ridge the derivative neglects, of its order.
TEST(LwrRegression, WidthGradientMatchesFiniteDifferences) {
  const auto m = curved_field();
  for (const double ridge : {0.0, 1e-6}) {
    SCOPED_TRACE(ridge);
    mimic::lwr::LocalRegression regression(m, ridge);
    Eigen::VectorXd v(3), x_hat(3), v_plus(3), v_minus(3);
    Eigen::MatrixXd gradient(3, 3);
    for (const Eigen::Index e : {Eigen::Index{5}, Eigen::Index{130}, Eigen::Index{233}}) {
      const Eigen::Index first = e < 120 ? 0 : 120, last = first + 120;
      regression.set_bandwidth(m.bandwidth);
      ASSERT_TRUE(regression.predict(m.positions.col(e), v, x_hat, first, last).ok);
      regression.velocity_width_gradient(gradient);
      const double eps = 1e-5;
      for (int d = 0; d < 3; ++d) {
        Eigen::VectorXd h = m.bandwidth;
        h(d) *= std::exp(eps);
        regression.set_bandwidth(h);
        ASSERT_TRUE(regression.predict(m.positions.col(e), v_plus, x_hat, first, last).ok);
        h(d) = m.bandwidth(d) * std::exp(-eps);
        regression.set_bandwidth(h);
        ASSERT_TRUE(regression.predict(m.positions.col(e), v_minus, x_hat, first, last).ok);
        const Eigen::VectorXd numeric = (v_plus - v_minus) / (2 * eps);
        EXPECT_GT(numeric.norm(), 1e-3);  // the width matters here: the check is not vacuous
        // The ridge's neglected rescaling is of the ridge's order: measured 2.2e-6 at ridge 1e-6
        // (clang 14; under 1e-6 with GCC 12), against differences accurate to about 1e-9.
        EXPECT_LT((gradient.col(d) - numeric).norm(), 1e-6 + 1e-5 * numeric.norm() + 5 * ridge)
            << "d = " << d << ", e = " << e << "\nanalytic " << gradient.col(d).transpose()
            << "\nnumeric  " << numeric.transpose();
      }
    }
  }
}
