// Dynamic Time Warping (see dtw.hpp).
#include "core/math/dtw.hpp"

#include <algorithm>
#include <cmath>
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

/// The rows of C, computed the same way by every variant (so a recomputed row equals the first
/// bit for bit): the local costs ||a_i - b_j|| of a row first, over b transposed so that the
/// loop over j is contiguous (it vectorises, square roots included), then the recursion
///   C(i, j) = local(j) + min(min(C(i-1, j-1), C(i-1, j)), C(i, j-1)),
/// whose only serial chain is the last min and the sum.
class CostRows {
 public:
  CostRows(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
      : a_(a), bt_(b.transpose()), local_(static_cast<std::size_t>(b.cols())) {}

  /// ||a_i - b_j|| for j = 0..n-1.
  const double* local(Eigen::Index i, Eigen::Index n) {
    double* out = local_.data();
    std::fill(out, out + n, 0.0);
    for (Eigen::Index d = 0; d < a_.rows(); ++d) {
      const double x = a_(d, i);
      const double* y = bt_.col(d).data();
      for (Eigen::Index j = 0; j < n; ++j) {
        const double e = x - y[j];
        out[j] += e * e;
      }
    }
    for (Eigen::Index j = 0; j < n; ++j) out[j] = std::sqrt(out[j]);
    return out;
  }

  /// Row i of C over columns 0..n-1 into `row`, from row i-1 in `above` (null for i = 0).
  void row(Eigen::Index i, const double* above, double* row, Eigen::Index n) {
    const double* c = local(i, n);
    if (!above) {
      row[0] = c[0];
      for (Eigen::Index j = 1; j < n; ++j) row[j] = c[j] + row[j - 1];
      return;
    }
    row[0] = c[0] + above[0];
    for (Eigen::Index j = 1; j < n; ++j)
      row[j] = c[j] + std::min(std::min(above[j - 1], above[j]), row[j - 1]);
  }

 private:
  const Eigen::MatrixXd& a_;
  Eigen::MatrixXd bt_;  ///< Tb x D
  std::vector<double> local_;
};

/// One step of the way back from (i, j), given C(i-1, j-1), C(i-1, j), C(i, j-1) (read only
/// where they exist): diagonal first, then (i-1, j), then (i, j-1) on ties.
void step_back(Eigen::Index& i, Eigen::Index& j, const double* above, const double* row) {
  if (i == 0) {
    --j;
  } else if (j == 0) {
    --i;
  } else {
    const double diag = above[j - 1], up = above[j], left = row[j - 1];
    if (diag <= up && diag <= left) {
      --i;
      --j;
    } else if (up <= left) {
      --i;
    } else {
      --j;
    }
  }
}

/// The way back through rows lo..hi-1 (recursive checkpointing, dtw.hpp). `start` holds row
/// lo-1 over at least `n` columns (null for lo = 0); the path is at (hi-1, j), j < n. Appends
/// the cells from (hi-1, j) up to, not including, the first in row lo-1, end first; returns that
/// cell's column (-1 when the path ended at (0, 0)). The first block traced (the bottom one)
/// sets out.cost = C(Ta-1, Tb-1).
Eigen::Index trace_block(CostRows& rows_of_c, Eigen::Index lo, Eigen::Index hi, const double* start,
                         Eigen::Index n, Eigen::Index j, std::size_t max_cells, DtwResult& out) {
  const Eigen::Index rows = hi - lo;
  const auto rows_fit =
      std::max<Eigen::Index>(1, static_cast<Eigen::Index>(max_cells / static_cast<std::size_t>(n)));
  if (rows <= rows_fit) {  // the block whole: rows lo..hi-1 of C over columns 0..n-1
    std::vector<double> block(static_cast<std::size_t>(rows * n));
    auto row_of = [&](Eigen::Index i) -> const double* {
      return i < lo ? start : block.data() + (i - lo) * n;
    };
    for (Eigen::Index i = lo; i < hi; ++i)
      rows_of_c.row(i, i == 0 ? nullptr : row_of(i - 1), block.data() + (i - lo) * n, n);
    if (out.path.empty()) out.cost = block[static_cast<std::size_t>((rows - 1) * n + j)];
    Eigen::Index i = hi - 1;
    while (i >= lo) {
      out.path.emplace_back(i, j);
      if (i == 0 && j == 0) return -1;
      step_back(i, j, i > 0 ? row_of(i - 1) : nullptr, row_of(i));
    }
    return j;
  }
  // Parts of equal rows, the last row of each but the last kept (the checkpoints: at most
  // max_cells doubles, or one row), then the parts traced bottom up.
  const Eigen::Index parts = std::clamp<Eigen::Index>((rows + rows_fit - 1) / rows_fit, 2,
                                                      std::max<Eigen::Index>(2, rows_fit));
  const Eigen::Index part_rows = (rows + parts - 1) / parts;
  std::vector<Eigen::Index> first_row;  // of each part
  for (Eigen::Index r = lo; r < hi; r += part_rows) first_row.push_back(r);
  const auto num_parts = static_cast<Eigen::Index>(first_row.size());
  auto first = [&](Eigen::Index p) { return first_row[static_cast<std::size_t>(p)]; };
  std::vector<double> checkpoints(static_cast<std::size_t>((num_parts - 1) * n));
  std::vector<double> previous(static_cast<std::size_t>(n)), current(previous.size());
  if (start) std::copy(start, start + n, previous.begin());
  for (Eigen::Index p = 0; p + 1 < num_parts; ++p) {
    for (Eigen::Index i = first(p); i < first(p + 1); ++i) {
      rows_of_c.row(i, i == 0 ? nullptr : previous.data(), current.data(), n);
      std::swap(previous, current);
    }
    std::copy(previous.begin(), previous.end(), checkpoints.begin() + p * n);
  }
  for (Eigen::Index p = num_parts - 1; p >= 0 && j >= 0; --p) {
    const double* above = p == 0 ? start : checkpoints.data() + (p - 1) * n;
    // The path left the part below at column j: only columns 0..j matter from here up.
    j = trace_block(rows_of_c, first(p), p + 1 < num_parts ? first(p + 1) : hi, above, j + 1, j,
                    max_cells, out);
  }
  return j;
}

}  // namespace

DtwResult dtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, std::size_t max_cells) {
  check_sequences(a, b);
  if (max_cells < 1) throw Error("dtw: max_cells must be >= 1");
  if (static_cast<double>(a.cols()) * static_cast<double>(b.cols()) <=
      static_cast<double>(max_cells))
    return dtw_full_matrix(a, b);
  CostRows rows(a, b);
  DtwResult result;
  result.path.reserve(static_cast<std::size_t>(a.cols() + b.cols() - 1));
  trace_block(rows, 0, a.cols(), nullptr, b.cols(), b.cols() - 1, max_cells, result);
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

DtwResult dtw_full_matrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  check_sequences(a, b);
  const Eigen::Index na = a.cols();
  const Eigen::Index nb = b.cols();
  if (static_cast<double>(na) * static_cast<double>(nb) >
      static_cast<double>(std::numeric_limits<std::size_t>::max() / sizeof(double))) {
    throw Error("dtw: sequences too long for a full cost matrix");
  }
  // C(i, j) at cost[i * nb + j].
  std::vector<double> cost(static_cast<std::size_t>(na * nb));
  CostRows rows(a, b);
  for (Eigen::Index i = 0; i < na; ++i)
    rows.row(i, i == 0 ? nullptr : cost.data() + (i - 1) * nb, cost.data() + i * nb, nb);
  DtwResult result;
  result.cost = cost[static_cast<std::size_t>(na * nb - 1)];
  // Back from the end.
  Eigen::Index i = na - 1, j = nb - 1;
  result.path.reserve(static_cast<std::size_t>(na + nb - 1));
  result.path.emplace_back(i, j);
  while (i > 0 || j > 0) {
    step_back(i, j, i > 0 ? cost.data() + (i - 1) * nb : nullptr, cost.data() + i * nb);
    result.path.emplace_back(i, j);
  }
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

DtwDistance dtw_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  check_sequences(a, b);
  const Eigen::Index na = a.cols();
  const Eigen::Index nb = b.cols();
  CostRows rows(a, b);
  // Row i-1 and row i of C, and of the path lengths.
  std::vector<double> previous(static_cast<std::size_t>(nb)), current(previous.size());
  std::vector<Eigen::Index> previous_length(previous.size()), current_length(previous.size());
  for (Eigen::Index i = 0; i < na; ++i) {
    const double* c = rows.local(i, nb);
    if (i == 0) {
      current[0] = c[0];
      current_length[0] = 1;
      for (Eigen::Index j = 1; j < nb; ++j) {
        current[j] = c[j] + current[j - 1];
        current_length[j] = j + 1;
      }
    } else {
      current[0] = c[0] + previous[0];
      current_length[0] = previous_length[0] + 1;
      for (Eigen::Index j = 1; j < nb; ++j) {
        // The predecessor the way back in dtw() takes: diagonal, then (i-1, j), then (i, j-1)
        // (its value is CostRows::row's min).
        const double diag = previous[j - 1], up = previous[j], left = current[j - 1];
        double best;
        Eigen::Index length;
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
        current[j] = c[j] + best;
        current_length[j] = length + 1;
      }
    }
    std::swap(previous, current);
    std::swap(previous_length, current_length);
  }
  return {previous[static_cast<std::size_t>(nb - 1)],
          previous_length[static_cast<std::size_t>(nb - 1)]};
}

}  // namespace mimic
