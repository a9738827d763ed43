// Velocities from positions, for data that comes without them (Sec. II needs x and x_dot
// for every sample: the HMM encodes {x, x_dot} jointly).
//
// Second-order finite differences on a possibly non-uniform grid: at every sample the
// derivative of the quadratic through three neighbouring samples. Interior samples use
// (k-1, k, k+1), the first sample the one-sided (0, 1, 2) and the last (T-3, T-2, T-1).
// So a quadratic x(t) is differentiated exactly everywhere, whatever the spacing. With
// h1 = t_k - t_{k-1}, h2 = t_{k+1} - t_k the interior formula is
//   x'_k = -h2/(h1(h1+h2)) x_{k-1} + (h2-h1)/(h1 h2) x_k + h1/(h2(h1+h2)) x_{k+1},
// which is (x_{k+1} - x_{k-1}) / (2h) on a uniform grid (MATLAB's gradient in the interior).
#pragma once

#include <Eigen/Core>

namespace mimic {

/// position: D x T (column k = sample k); t: T strictly increasing times.
/// Returns D x T velocities. T = 2 gives the two-point slope at both samples, T = 1 zeros,
/// T = 0 an empty D x 0 matrix. Throws mimic::Error (argument) if t.size() != T or t is
/// not strictly increasing.
Eigen::MatrixXd central_differences(const Eigen::MatrixXd& position, const Eigen::VectorXd& t);

}  // namespace mimic
