// L_min and L_max of Eq. (4) over a box, against a dense grid.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/math/likelihood_bounds.hpp"

namespace {

std::vector<mimic::math::GaussianDensity> two_gaussians() {
  Eigen::Matrix2d a, b;
  a << 0.04, 0.01, 0.01, 0.02;
  b << 0.5, -0.2, -0.2, 0.3;
  return {mimic::math::GaussianDensity(Eigen::Vector2d(0.2, 0.1), a),
          mimic::math::GaussianDensity(Eigen::Vector2d(-0.5, 0.4), b)};
}

mimic::math::Box unit_box() { return {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)}; }

/// min over a 401 x 401 grid of f(x).
template <class F>
double grid_min(F f) {
  double m = INFINITY;
  for (int i = 0; i <= 400; ++i)
    for (int j = 0; j <= 400; ++j)
      m = std::min(m, f(Eigen::Vector2d(-1 + i / 200.0, -1 + j / 200.0)));
  return m;
}

}  // namespace

TEST(LikelihoodBounds, PaperBoundsAreThePeakAndTheWorstVertex) {
  const auto g = two_gaussians();
  const auto b = mimic::math::likelihood_bounds(g, unit_box());
  EXPECT_DOUBLE_EQ(b.max, std::max(g[0].log_peak(), g[1].log_peak()));
  // min over i and x of a concave quadratic lies at a vertex: no grid point is lower.
  const double grid = grid_min([&](const Eigen::Vector2d& x) {
    return std::min(g[0].log_density(Eigen::VectorXd(x)), g[1].log_density(Eigen::VectorXd(x)));
  });
  EXPECT_NEAR(b.min, grid, 1e-9 * std::abs(grid));
  EXPECT_TRUE(b.exact_min);
}

TEST(LikelihoodBounds, ClosestMinimumMatchesADenseGrid) {
  const auto g = two_gaussians();
  auto closest = [&](const Eigen::Vector2d& x) {
    return std::max(g[0].log_density(Eigen::VectorXd(x)), g[1].log_density(Eigen::VectorXd(x)));
  };
  const double grid = grid_min(closest);
  const double estimate = mimic::math::closest_likelihood_min(g, unit_box());
  // An estimate from sample points can only be at or above the true minimum; with the vertices
  // and 4096 Halton points it is within 1 % of the range of L over the box here.
  const double range = std::max(g[0].log_peak(), g[1].log_peak()) - grid;
  EXPECT_GE(estimate, grid - 1e-9);
  EXPECT_LT(estimate - grid, 0.01 * range);
  // And it is far above the paper's bound, which takes the worst Gaussian at the worst vertex.
  EXPECT_GT(estimate, mimic::math::likelihood_bounds(g, unit_box()).min);
}

TEST(LikelihoodBounds, RejectAnEmptyOrInvertedBox) {
  const auto g = two_gaussians();
  EXPECT_THROW(mimic::math::likelihood_bounds({}, unit_box()), mimic::Error);
  EXPECT_THROW(mimic::math::likelihood_bounds(g, {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 2)}),
               mimic::Error);
  EXPECT_THROW(mimic::math::closest_likelihood_min({}, unit_box()), mimic::Error);
}
