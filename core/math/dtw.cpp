// Dynamic Time Warping (see dtw.hpp).
#include "core/math/dtw.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "core/common/error.hpp"

namespace mimic {

namespace {

void check_sequences(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() < 1 || b.cols() < 1) {
    std::ostringstream s;
    s << "dtw: sequences are " << a.rows() << " x " << a.cols() << " and " << b.rows() << " x "
      << b.cols() << " (expected the same dimension and at least one sample each)";
    throw Error(s.str());
  }
}

}  // namespace

DtwResult dtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  check_sequences(a, b);
  const Eigen::Index na = a.cols();
  const Eigen::Index nb = b.cols();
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

DtwDistance dtw_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  check_sequences(a, b);
  const Eigen::Index na = a.cols();
  const auto nb = static_cast<std::size_t>(b.cols());
  // Row i-1 and row i of C, and of the path lengths.
  std::vector<double> previous(nb), current(nb);
  std::vector<Eigen::Index> previous_length(nb), current_length(nb);
  for (Eigen::Index i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      const double local = (a.col(i) - b.col(static_cast<Eigen::Index>(j))).norm();
      double best = 0.0;
      Eigen::Index length = 0;
      if (i == 0 && j == 0) {
      } else if (i == 0) {
        best = current[j - 1];
        length = current_length[j - 1];
      } else if (j == 0) {
        best = previous[0];
        length = previous_length[0];
      } else {
        // The predecessor the way back in dtw() takes: diagonal, then (i-1, j), then (i, j-1).
        const double diag = previous[j - 1], up = previous[j], left = current[j - 1];
        if (diag <= up && diag <= left) {
          best = diag;
          length = previous_length[j - 1];
        } else if (up <= left) {
          best = up;
          length = previous_length[j];
        } else {
          best = left;
          length = current_length[j - 1];
        }
      }
      current[j] = local + best;
      current_length[j] = length + 1;
    }
    std::swap(previous, current);
    std::swap(previous_length, current_length);
  }
  return {previous[nb - 1], previous_length[nb - 1]};
}

}  // namespace mimic
