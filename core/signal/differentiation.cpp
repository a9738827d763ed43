// Second-order finite differences on a non-uniform grid (see differentiation.hpp).
#include "core/signal/differentiation.hpp"

#include <sstream>

#include "core/common/error.hpp"

namespace mimic {

Eigen::MatrixXd central_differences(const Eigen::MatrixXd& position, const Eigen::VectorXd& t) {
  const Eigen::Index T = position.cols();
  if (t.size() != T) {
    std::ostringstream s;
    s << "central_differences: t has " << t.size() << " entries but position has " << T
      << " samples (expected one time per sample)";
    throw Error(s.str());
  }
  for (Eigen::Index k = 1; k < T; ++k) {
    if (!(t(k) > t(k - 1))) {
      std::ostringstream s;
      s << "central_differences: t is not strictly increasing at sample " << k + 1;
      throw Error(s.str());
    }
  }
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(position.rows(), T);
  if (T < 2) return v;
  if (T == 2) {
    v.col(0) = (position.col(1) - position.col(0)) / (t(1) - t(0));
    v.col(1) = v.col(0);
    return v;
  }
  // First sample: derivative at t_0 of the quadratic through samples 0, 1, 2.
  {
    const double h1 = t(1) - t(0), h2 = t(2) - t(1);
    v.col(0) = -(2.0 * h1 + h2) / (h1 * (h1 + h2)) * position.col(0) +
               (h1 + h2) / (h1 * h2) * position.col(1) - h1 / (h2 * (h1 + h2)) * position.col(2);
  }
  // Interior: derivative at t_k of the quadratic through samples k-1, k, k+1.
  for (Eigen::Index k = 1; k + 1 < T; ++k) {
    const double h1 = t(k) - t(k - 1), h2 = t(k + 1) - t(k);
    v.col(k) = -h2 / (h1 * (h1 + h2)) * position.col(k - 1) +
               (h2 - h1) / (h1 * h2) * position.col(k) +
               h1 / (h2 * (h1 + h2)) * position.col(k + 1);
  }
  // Last sample: derivative at t_{T-1} of the quadratic through samples T-3, T-2, T-1.
  {
    const Eigen::Index k = T - 1;
    const double h1 = t(k - 1) - t(k - 2), h2 = t(k) - t(k - 1);
    v.col(k) = h2 / (h1 * (h1 + h2)) * position.col(k - 2) -
               (h1 + h2) / (h1 * h2) * position.col(k - 1) +
               (h1 + 2.0 * h2) / (h2 * (h1 + h2)) * position.col(k);
  }
  return v;
}

}  // namespace mimic
