#include "core/math/terminal_dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace mimic::math {

TerminalSystem terminal_system(const Gaussian& state, const Eigen::VectorXd& goal,
                               const TerminalOptions& options) {
  const Eigen::Index D = goal.size();
  if (D < 1 || state.mean.size() != 2 * D || state.covariance.rows() != 2 * D ||
      state.covariance.cols() != 2 * D)
    throw Error("terminal_system: expected a Gaussian over 2D = " + std::to_string(2 * D) +
                    " dimensions and a goal of D",
                ErrorKind::argument);
  if (!(options.ridge >= 0) || !(options.rate_fraction > 0) || !(options.min_contraction >= 0))
    throw Error("terminal_system: ridge and min_contraction must be >= 0, rate_fraction > 0",
                ErrorKind::argument);
  const Eigen::VectorXd mx = state.mean.head(D), mv = state.mean.tail(D);
  const Eigen::MatrixXd Sxx = state.covariance.topLeftCorner(D, D);
  const Eigen::MatrixXd Svx = state.covariance.bottomLeftCorner(D, D);
  const Eigen::MatrixXd Svv = state.covariance.bottomRightCorner(D, D);
  const Eigen::VectorXd e = mx - goal;

  // The state's moments about the goal.
  const Eigen::MatrixXd Cxx = Sxx + e * e.transpose();
  const Eigen::MatrixXd Cvx = Svx + mv * e.transpose();
  const double trace_xx = Cxx.trace(), trace_vv = Svv.trace() + mv.squaredNorm();
  if (!Cxx.allFinite() || !Cvx.allFinite() || !std::isfinite(trace_vv) || !(trace_xx > 0))
    throw Error("terminal_system: the state has no finite spread about the goal",
                ErrorKind::numeric);

  TerminalSystem t;
  t.rate = std::max(std::sqrt(trace_vv / trace_xx), options.min_contraction);  // speed / distance
  if (!(t.rate > 0))
    throw Error("terminal_system: the state neither moves nor has a rate floor",
                ErrorKind::numeric);

  // Least squares through the goal, shrunk towards -r I: A (C_xx + ρ I) = C_ẋx - ρ r I.
  const double rho = options.ridge * trace_xx / static_cast<double>(D);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(D, D);
  const Eigen::MatrixXd lhs = Cxx + rho * I;  // symmetric positive definite
  const Eigen::MatrixXd rhs = Cvx - rho * t.rate * I;
  t.A = lhs.ldlt().solve(rhs.transpose()).transpose();  // A = rhs lhs⁻¹, lhs symmetric

  // SEDS's condition on this state: the symmetric part at most -rate_fraction r.
  const double margin = std::max(options.rate_fraction * t.rate, options.min_contraction);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> sym(0.5 * (t.A + t.A.transpose()),
                                                           Eigen::EigenvaluesOnly);
  const double top = sym.eigenvalues().maxCoeff();
  if (top > -margin) t.A -= (top + margin) * I;
  t.contraction = -std::min(top, -margin);
  t.A_inverse = t.A.inverse();  // invertible: xᵀ A x <= -margin |x|² for every x
  if (!t.A.allFinite() || !t.A_inverse.allFinite())
    throw Error("terminal_system: the anchored dynamics are not finite", ErrorKind::numeric);

  // The Gaussian whose GMR of ẋ given x is A*(x - g), position marginal and Σ^ẋ|x kept.
  const Eigen::MatrixXd conditional = Svv - Svx * Sxx.ldlt().solve(Svx.transpose());
  t.gaussian = state;
  t.gaussian.mean.tail(D) = t.A * e;
  t.gaussian.covariance.bottomLeftCorner(D, D) = t.A * Sxx;
  t.gaussian.covariance.topRightCorner(D, D) = (t.A * Sxx).transpose();
  Eigen::MatrixXd vv = t.A * Sxx * t.A.transpose() + conditional;
  t.gaussian.covariance.bottomRightCorner(D, D) = 0.5 * (vv + vv.transpose());
  if (!t.gaussian.mean.allFinite() || !t.gaussian.covariance.allFinite())
    throw Error("terminal_system: the anchored state's Gaussian is not finite (rate too high?)",
                ErrorKind::numeric);
  return t;
}

}  // namespace mimic::math
