#include "core/math/likelihood_bounds.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <utility>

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

namespace {

/// The radical inverse of i in base b (one coordinate of the Halton sequence).
double radical_inverse(std::uint64_t i, std::uint64_t b) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= static_cast<double>(b);
    r += f * static_cast<double>(i % b);
    i /= b;
  }
  return r;
}

constexpr std::uint64_t kPrimes[] = {2,  3,  5,  7,   11,  13,  17,  19,  23,  29, 31,
                                     37, 41, 43, 47,  53,  59,  61,  67,  71,  73, 79,
                                     83, 89, 97, 101, 103, 107, 109, 113, 127, 131};

}  // namespace

double closest_likelihood_min(const std::vector<GaussianDensity>& densities, const Box& w,
                              int samples) {
  if (densities.empty()) throw Error("closest_likelihood_min: no Gaussians");
  // Every point at once: one triangular solve per Gaussian over all the points (issue 13: a
  // solve per point and Gaussian was a quarter of the hmm fit).
  const Eigen::MatrixXd points = workspace_points(w, samples);
  Eigen::VectorXd best =
      Eigen::VectorXd::Constant(points.cols(), -std::numeric_limits<double>::infinity());
  Eigen::VectorXd log_density(points.cols());
  for (const GaussianDensity& g : densities) {
    g.log_density_columns(points, log_density);
    best = best.cwiseMax(log_density);
  }
  return best.minCoeff();
}

double lowest_over_workspace(const Box& w, const std::function<double(const Eigen::VectorXd&)>& f,
                             int samples) {
  const Eigen::MatrixXd points = workspace_points(w, samples);
  double lowest = std::numeric_limits<double>::infinity();
  for (Eigen::Index p = 0; p < points.cols(); ++p) lowest = std::min(lowest, f(points.col(p)));
  return lowest;
}

namespace {

/// The Halton points of the unit cube, D x samples, computed once per (D, samples) and kept:
/// every fit asks for the same few thousand (a radical inverse is a dozen divisions).
const Eigen::MatrixXd& unit_halton(Eigen::Index D, int samples) {
  static std::mutex guard;
  static std::map<std::pair<Eigen::Index, int>, Eigen::MatrixXd> kept;
  const std::lock_guard<std::mutex> lock(guard);
  auto [it, fresh] = kept.try_emplace({D, samples});
  if (fresh) {
    Eigen::MatrixXd& u = it->second;
    u.resize(D, samples);
    for (int n = 1; n <= samples; ++n)
      for (Eigen::Index d = 0; d < D; ++d) {
        // Halton in the first 32 dimensions; beyond, shifted copies (still deterministic).
        const double h = radical_inverse(static_cast<std::uint64_t>(n), kPrimes[d % 32]);
        u(d, n - 1) = d < 32 ? h : std::fmod(h + static_cast<double>(d / 32) / 3.0, 1.0);
      }
  }
  return it->second;
}

}  // namespace

Eigen::MatrixXd workspace_points(const Box& w, int samples) {
  const Eigen::Index D = w.lower.size();
  const std::uint64_t vertices = D <= kExactVertexLimit ? std::uint64_t{1} << D : 0;
  samples = std::max(samples, 0);
  Eigen::MatrixXd x(D, static_cast<Eigen::Index>(vertices) + samples);
  for (std::uint64_t v = 0; v < vertices; ++v)
    for (Eigen::Index d = 0; d < D; ++d)
      x(d, static_cast<Eigen::Index>(v)) = (v >> d) & 1u ? w.upper(d) : w.lower(d);
  const Eigen::VectorXd width = w.upper - w.lower;
  x.rightCols(samples) =
      (unit_halton(D, samples).array().colwise() * width.array()).colwise() + w.lower.array();
  return x;
}

}  // namespace mimic::math
