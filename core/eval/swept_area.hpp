// Swept error area (SEA; Khansari-Zadeh & Billard, RAS 2014, Eq. 14): the area swept between a
// reproduction and a demonstration sampled at the same times,
//   SEA = Σ_{k=0}^{T-2} A(x'_k, x'_{k+1}, x_{k+1}, x_k),
// A the area of the quadrilateral between samples k and k + 1 of both (mm² for LASA).
//
// Choices (lasa-reference.md; the paper's Eq. 14 writes the shoelace formula):
// - D = 2: the shoelace formula, except where the quadrilateral is a bow tie (the two paths
//   cross between k and k + 1, or its rungs x'_k x_k and x'_{k+1} x_{k+1} cross): it is split at
//   the crossing point into its two triangles and their areas are added (the shoelace formula
//   would give their difference, so crossing paths would sweep less than parallel ones).
// - D != 2: the quadrilateral is not planar in general; its area is taken as the smaller of its
//   two triangulations (either diagonal), which is exact for a simple planar quadrilateral.
#pragma once

#include <Eigen/Core>

namespace mimic {

/// The area of the quadrilateral a → b → c → d (D-dimensional points, the order of its
/// boundary), with the choices above.
double quadrilateral_area(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                          const Eigen::VectorXd& c, const Eigen::VectorXd& d);

/// reproduction, demo: D x T each (the same times; T >= 1, T = 1 sweeps nothing). Throws
/// mimic::Error (argument) for other shapes.
double swept_error_area(const Eigen::MatrixXd& reproduction, const Eigen::MatrixXd& demo);

}  // namespace mimic
