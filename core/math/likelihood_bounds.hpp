// The bounds L_min and L_max of the adaptive stiffness, Eq. (4):
//   L_max = max_i log N(μ_i^x; μ_i^x, Σ_i^x)            (the highest peak),
//   L_min = min_{i, x ∈ W} log N(x; μ_i^x, Σ_i^x)       (the lowest value over the workspace W).
// W is an axis-aligned box. log N is a concave quadratic in x, so its minimum over a
// box lies at a vertex: for D <= kExactVertexLimit every vertex is visited (exact);
// above, the Mahalanobis distance is bounded by λ_max(Σ⁻¹) times the squared
// Euclidean distance to the farthest vertex (which has a closed form), giving a
// lower bound on L_min (a conservative, slightly more negative value). Documented
// choice: exact where cheap, a guaranteed bound elsewhere.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/math/gaussian.hpp"

namespace mimic::math {

/// An axis-aligned box; lower, upper: D.
struct Box {
  Eigen::VectorXd lower, upper;
};

inline constexpr int kExactVertexLimit = 12;

/// The bounding box of the columns of `points` (D x N), widened on every side by
/// `margin` times its extent in that dimension (and by at least `min_width`).
Box bounding_box(const Eigen::MatrixXd& points, double margin, double min_width = 1e-9);

struct LikelihoodBounds {
  double min = 0.0;
  double max = 0.0;
  bool exact_min = true;  ///< false when L_min is the bound used for D > kExactVertexLimit
};

/// Eq. (4) bounds of a set of position-marginal densities over workspace W.
LikelihoodBounds likelihood_bounds(const std::vector<GaussianDensity>& position_densities,
                                   const Box& workspace);

/// The lowest value over W of L(x) = max_i log N(x; μ_i, Σ_i) (the "closest Gaussian" reading
/// of L used by the controller), rather than Eq. (4)'s min over i and x. A maximum of concave
/// functions has no closed-form minimum over a box, so this is estimated on the box's vertices
/// (up to D = kExactVertexLimit) plus `samples` points of a Halton sequence in W: an upper
/// estimate of the true minimum, deterministic.
double closest_likelihood_min(const std::vector<GaussianDensity>& position_densities,
                              const Box& workspace, int samples = 4096);

/// The lowest value of f over W, estimated as closest_likelihood_min does (the vertices up to
/// D = kExactVertexLimit, then `samples` Halton points): L_min of Eq. (4) for any reading of
/// L(x) an encoder has (a kernel density, receptive-field activations).
double lowest_over_workspace(const Box& workspace,
                             const std::function<double(const Eigen::VectorXd&)>& f,
                             int samples = 4096);

/// The points those estimates visit, D x P: every vertex of W (D <= kExactVertexLimit), then
/// `samples` Halton points in W.
Eigen::MatrixXd workspace_points(const Box& workspace, int samples);

}  // namespace mimic::math
