#include "core/math/state_contraction.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace mimic::math {

namespace {

// A_i = Σ^ẋx (Σ^x)⁻¹ of a state over [x; ẋ], with the factor of Σ^x it was solved with.
struct StateRegression {
  Eigen::Index D;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::MatrixXd A;
};

StateRegression state_regression(const Gaussian& state, double bound, const char* who) {
  const Eigen::Index n = state.mean.size();
  if (n < 2 || n % 2 != 0 || state.covariance.rows() != n || state.covariance.cols() != n)
    throw Error(std::string(who) + ": expected a Gaussian over [x; ẋ] (2D dimensions)",
                ErrorKind::argument);
  if (std::isnan(bound)) throw Error(std::string(who) + ": the bound is NaN", ErrorKind::argument);
  const Eigen::Index D = n / 2;
  StateRegression r{D, Eigen::LLT<Eigen::MatrixXd>(state.covariance.topLeftCorner(D, D)), {}};
  if (r.llt.info() != Eigen::Success || !state.covariance.allFinite())
    throw Error(std::string(who) + ": Σ^x is not positive definite", ErrorKind::numeric);
  r.A = r.llt.solve(state.covariance.bottomLeftCorner(D, D).transpose()).transpose();
  return r;
}

}  // namespace

Gaussian with_regression(const Gaussian& state, const Eigen::MatrixXd& A) {
  constexpr const char* who = "with_regression";
  const StateRegression r = state_regression(state, 0.0, who);
  if (A.rows() != r.D || A.cols() != r.D || !A.allFinite())
    throw Error(std::string(who) + ": expected a finite D x D A_i", ErrorKind::argument);
  const Eigen::Index D = r.D;
  const Eigen::MatrixXd Sxx = state.covariance.topLeftCorner(D, D);
  const Eigen::MatrixXd Svx = state.covariance.bottomLeftCorner(D, D);
  const Eigen::MatrixXd conditional =
      state.covariance.bottomRightCorner(D, D) - Svx * r.llt.solve(Svx.transpose());  // Σ^ẋ|x
  Gaussian out = state;
  const Eigen::MatrixXd AS = A * Sxx;
  out.covariance.bottomLeftCorner(D, D) = AS;
  out.covariance.topRightCorner(D, D) = AS.transpose();
  const Eigen::MatrixXd vv = AS * A.transpose() + conditional;
  out.covariance.bottomRightCorner(D, D) = 0.5 * (vv + vv.transpose());
  if (!out.covariance.allFinite())
    throw Error(std::string(who) + ": the rewritten state's Gaussian is not finite",
                ErrorKind::numeric);
  return out;
}

StateContraction bound_state_expansion(const Gaussian& state, double max_expansion) {
  constexpr const char* who = "bound_state_expansion";
  const StateRegression r = state_regression(state, max_expansion, who);
  Eigen::MatrixXd A = r.A;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> sym(0.5 * (A + A.transpose()));
  StateContraction out;
  out.gaussian = state;
  out.largest_expansion = sym.eigenvalues().maxCoeff();
  if (!(out.largest_expansion > max_expansion)) return out;
  const Eigen::VectorXd excess = (sym.eigenvalues().array() - max_expansion).max(0.0);
  A -= sym.eigenvectors() * excess.asDiagonal() * sym.eigenvectors().transpose();
  out.bounded = true;
  out.gaussian = with_regression(state, A);
  return out;
}

StateContraction bound_state_poles(const Gaussian& state, double max_real_part) {
  constexpr const char* who = "bound_state_poles";
  const StateRegression r = state_regression(state, max_real_part, who);
  const Eigen::RealSchur<Eigen::MatrixXd> schur(r.A);
  if (schur.info() != Eigen::Success)
    throw Error(std::string(who) + ": the real Schur form of A_i did not converge",
                ErrorKind::numeric);
  Eigen::MatrixXd T = schur.matrixT();
  StateContraction out;
  out.gaussian = state;
  out.largest_expansion = -INFINITY;
  const Eigen::Index D = r.D;
  for (Eigen::Index i = 0; i < D;) {
    // A 2 x 2 block on T's diagonal holds a complex pair α ± iβ with α its mean diagonal; a
    // shift of both diagonal entries by the same amount shifts α alone.
    const bool pair = i + 1 < D && T(i + 1, i) != 0.0;
    const Eigen::Index size = pair ? 2 : 1;
    const double alpha = pair ? 0.5 * (T(i, i) + T(i + 1, i + 1)) : T(i, i);
    out.largest_expansion = std::max(out.largest_expansion, alpha);
    if (alpha > max_real_part) {
      for (Eigen::Index j = i; j < i + size; ++j) T(j, j) -= alpha - max_real_part;
      out.bounded = true;
    }
    i += size;
  }
  if (!out.bounded) return out;
  const Eigen::MatrixXd& U = schur.matrixU();
  out.gaussian = with_regression(state, U * T * U.transpose());
  return out;
}

}  // namespace mimic::math
