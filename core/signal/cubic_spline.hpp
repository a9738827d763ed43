// Natural cubic spline through a set of knots: the "third-order spline fit" that turns a
// few random keypoints into a continuous perturbation force (Sec. III-C).
//
// Between knots x_i < x_{i+1} (h_i = x_{i+1} - x_i) the spline is
//   S(x) = M_i (x_{i+1} - x)^3 / (6 h_i) + M_{i+1} (x - x_i)^3 / (6 h_i)
//        + (y_i - M_i h_i^2 / 6) (x_{i+1} - x) / h_i + (y_{i+1} - M_{i+1} h_i^2 / 6) (x - x_i) /
//        h_i,
// with second derivatives M_i from the tridiagonal system (continuity of S')
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
//     = 6 ((y_{i+1} - y_i) / h_i - (y_i - y_{i-1}) / h_{i-1}),   i = 1..n-2,
// and the natural end conditions M_0 = M_{n-1} = 0, solved by the Thomas algorithm (the
// matrix is strictly diagonally dominant, so no pivoting is needed). Outside [x_0, x_{n-1}]
// the end cubic pieces are extended.
#pragma once

#include <vector>

namespace mimic {

class NaturalCubicSpline {
 public:
  /// x: n >= 2 strictly increasing finite knots; y: n finite values.
  /// Throws mimic::Error (argument) otherwise. Two knots give the straight line.
  NaturalCubicSpline(std::vector<double> x, std::vector<double> y);

  /// S(x), allocation-free.
  double operator()(double x) const noexcept;

  /// Second derivatives at the knots (M_0 = M_{n-1} = 0).
  const std::vector<double>& second_derivatives() const noexcept { return m_; }

 private:
  std::vector<double> x_, y_, m_;
};

}  // namespace mimic
