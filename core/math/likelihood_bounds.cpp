#include "core/math/likelihood_bounds.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.hpp"

namespace mimic::math {

Box bounding_box(const Eigen::MatrixXd& points, double margin, double min_width) {
  if (points.cols() == 0 || points.rows() == 0) throw Error("bounding_box: no points");
  Box box;
  box.lower = points.rowwise().minCoeff();
  box.upper = points.rowwise().maxCoeff();
  const Eigen::VectorXd extent = (box.upper - box.lower).cwiseMax(min_width);
  box.lower -= margin * extent;
  box.upper += margin * extent;
  return box;
}

LikelihoodBounds likelihood_bounds(const std::vector<GaussianDensity>& densities, const Box& w) {
  if (densities.empty()) throw Error("likelihood_bounds: no Gaussians");
  const Eigen::Index D = w.lower.size();
  if (w.upper.size() != D) throw Error("likelihood_bounds: workspace bounds differ in size");
  for (Eigen::Index d = 0; d < D; ++d)
    if (!(w.lower(d) < w.upper(d)))
      throw Error(
          "likelihood_bounds: workspace lower bound must be below upper bound in dimension " +
          std::to_string(d + 1));
  LikelihoodBounds b;
  b.max = -std::numeric_limits<double>::infinity();
  b.min = std::numeric_limits<double>::infinity();
  Eigen::VectorXd x(D), ws(D);
  for (const GaussianDensity& g : densities) {
    if (g.dim() != D) throw Error("likelihood_bounds: Gaussian and workspace dimensions differ");
    b.max = std::max(b.max, g.log_peak());
    if (D <= kExactVertexLimit) {
      for (std::uint64_t v = 0; v < (std::uint64_t{1} << D); ++v) {
        for (Eigen::Index d = 0; d < D; ++d) x(d) = (v >> d) & 1u ? w.upper(d) : w.lower(d);
        b.min = std::min(b.min, g.log_density(x, ws));
      }
    } else {
      b.exact_min = false;
      // Farthest vertex from μ in the Euclidean sense, per dimension.
      double far2 = 0.0;
      for (Eigen::Index d = 0; d < D; ++d) {
        const double m = g.mean()(d);
        const double e = std::max(std::abs(w.upper(d) - m), std::abs(m - w.lower(d)));
        far2 += e * e;
      }
      const Eigen::MatrixXd L = g.cholesky_factor();
      const Eigen::MatrixXd cov = L * L.transpose();
      const double lambda_min =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(cov).eigenvalues().minCoeff();
      b.min = std::min(b.min, g.log_normalizer() - 0.5 * far2 / std::max(lambda_min, 1e-300));
    }
  }
  return b;
}

}  // namespace mimic::math
