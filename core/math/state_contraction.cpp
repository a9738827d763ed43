#include "core/math/state_contraction.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace mimic::math {

StateContraction bound_state_expansion(const Gaussian& state, double max_expansion) {
  const Eigen::Index n = state.mean.size();
  if (n < 2 || n % 2 != 0 || state.covariance.rows() != n || state.covariance.cols() != n)
    throw Error("bound_state_expansion: expected a Gaussian over [x; ẋ] (2D dimensions)",
                ErrorKind::argument);
  if (std::isnan(max_expansion))
    throw Error("bound_state_expansion: max_expansion is NaN", ErrorKind::argument);
  const Eigen::Index D = n / 2;
  const Eigen::MatrixXd Sxx = state.covariance.topLeftCorner(D, D);
  const Eigen::MatrixXd Svx = state.covariance.bottomLeftCorner(D, D);
  const Eigen::MatrixXd Svv = state.covariance.bottomRightCorner(D, D);
  const Eigen::LLT<Eigen::MatrixXd> llt(Sxx);
  if (llt.info() != Eigen::Success || !state.covariance.allFinite())
    throw Error("bound_state_expansion: Σ^x is not positive definite", ErrorKind::numeric);
  Eigen::MatrixXd A = llt.solve(Svx.transpose()).transpose();  // A_i = Σ^ẋx (Σ^x)⁻¹

  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> sym(0.5 * (A + A.transpose()));
  StateContraction out;
  out.gaussian = state;
  out.largest_expansion = sym.eigenvalues().maxCoeff();
  if (!(out.largest_expansion > max_expansion)) return out;
  const Eigen::VectorXd excess = (sym.eigenvalues().array() - max_expansion).max(0.0);
  A -= sym.eigenvectors() * excess.asDiagonal() * sym.eigenvectors().transpose();
  out.bounded = true;

  const Eigen::MatrixXd conditional = Svv - Svx * llt.solve(Svx.transpose());  // Σ^ẋ|x
  const Eigen::MatrixXd AS = A * Sxx;
  out.gaussian.covariance.bottomLeftCorner(D, D) = AS;
  out.gaussian.covariance.topRightCorner(D, D) = AS.transpose();
  const Eigen::MatrixXd vv = AS * A.transpose() + conditional;
  out.gaussian.covariance.bottomRightCorner(D, D) = 0.5 * (vv + vv.transpose());
  if (!out.gaussian.covariance.allFinite())
    throw Error("bound_state_expansion: the bounded state's Gaussian is not finite",
                ErrorKind::numeric);
  return out;
}

}  // namespace mimic::math
