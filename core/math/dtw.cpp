// Dynamic Time Warping (see dtw.hpp).
#include "core/math/dtw.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "core/common/error.hpp"

namespace mimic {

DtwResult dtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::Index na = a.cols();
  const Eigen::Index nb = b.cols();
  if (a.rows() != b.rows() || na < 1 || nb < 1) {
    std::ostringstream s;
    s << "dtw: sequences are " << a.rows() << " x " << na << " and " << b.rows() << " x " << nb
      << " (expected the same dimension and at least one sample each)";
    throw Error(s.str());
  }
  if (static_cast<double>(na) * static_cast<double>(nb) >
      static_cast<double>(std::numeric_limits<std::size_t>::max() / sizeof(double))) {
    throw Error("dtw: sequences too long for a full cost matrix");
  }
  // C(i, j) at cost[i * nb + j].
  std::vector<double> cost(static_cast<std::size_t>(na * nb));
  const auto at = [nb](Eigen::Index i, Eigen::Index j) {
    return static_cast<std::size_t>(i * nb + j);
  };
  for (Eigen::Index i = 0; i < na; ++i) {
    for (Eigen::Index j = 0; j < nb; ++j) {
      const double local = (a.col(i) - b.col(j)).norm();
      double best;
      if (i == 0 && j == 0) {
        best = 0.0;
      } else if (i == 0) {
        best = cost[at(0, j - 1)];
      } else if (j == 0) {
        best = cost[at(i - 1, 0)];
      } else {
        best = std::min({cost[at(i - 1, j - 1)], cost[at(i - 1, j)], cost[at(i, j - 1)]});
      }
      cost[at(i, j)] = local + best;
    }
  }
  DtwResult result;
  result.cost = cost[at(na - 1, nb - 1)];
  // Back from the end: diagonal first, then (i-1, j), then (i, j-1) on ties.
  Eigen::Index i = na - 1, j = nb - 1;
  result.path.reserve(static_cast<std::size_t>(na + nb - 1));
  result.path.emplace_back(i, j);
  while (i > 0 || j > 0) {
    if (i == 0) {
      --j;
    } else if (j == 0) {
      --i;
    } else {
      const double diag = cost[at(i - 1, j - 1)];
      const double up = cost[at(i - 1, j)];
      const double left = cost[at(i, j - 1)];
      if (diag <= up && diag <= left) {
        --i;
        --j;
      } else if (up <= left) {
        --i;
      } else {
        --j;
      }
    }
    result.path.emplace_back(i, j);
  }
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

}  // namespace mimic
