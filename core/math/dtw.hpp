// Dynamic Time Warping between two trajectories: the alignment behind metric M2 (Sec. III-C,
// "the reproduced motion is first temporally aligned with the demonstrations through DTW").
//
// Local cost: the Euclidean distance ||a_i - b_j||. Steps (1,0), (0,1), (1,1), no window,
// no slope constraint; the path runs from (0, 0) to (Ta-1, Tb-1) and the cost is the sum of
// the local costs along it (the DTWD of lasa-reference.md). Cumulative costs
//   C(i, j) = ||a_i - b_j|| + min(C(i-1, j-1), C(i-1, j), C(i, j-1))
// Ties on the way back are broken in the order diagonal, then (i-1, j), then (i, j-1), so
// equal sequences give the diagonal.
//
// Memory (issue 13): dtw_full_matrix() keeps C whole (Ta x Tb doubles: 20 GB for two
// 50 000-sample recordings). dtw() gives the same path from at most about 3 `max_cells` doubles
// plus O(Tb) per level: the rows are computed once, keeping every few-th row (checkpoints); the
// way back then recomputes one block of rows at a time from the checkpoint above it, bottom
// block first. Blocks that do not fit are split again (recursive checkpointing; two levels
// for 50 000 x 50 000 at the default budget), and a block is recomputed only up to the column
// where the path left the block below (the path is monotone). The arithmetic of every cell is
// the same, so the costs and the path equal dtw_full_matrix()'s exactly, at about 2-3 times
// its time when C does not fit in max_cells.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <utility>
#include <vector>

namespace mimic {

struct DtwResult {
  double cost = 0.0;  ///< sum of the local costs along the path
  std::vector<std::pair<Eigen::Index, Eigen::Index>> path;  ///< (i, j) pairs, (0,0) first
};

/// 2^22 cells: 32 MiB for a block of C or a level's checkpoints.
inline constexpr std::size_t kDtwMaxCells = std::size_t{1} << 22;

/// a: D x Ta, b: D x Tb (same D, Ta, Tb >= 1). Throws mimic::Error (argument) otherwise. The
/// full matrix when Ta · Tb <= max_cells, else checkpointed (above); max_cells >= 1.
DtwResult dtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
              std::size_t max_cells = kDtwMaxCells);

/// The textbook algorithm, C kept whole (O(Ta Tb) memory): the reference dtw() equals.
DtwResult dtw_full_matrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

/// The cost of dtw() and the length of its path, without the path: the same recursion kept two
/// rows at a time, each cell carrying the length of the path that reaches it through the
/// predecessor the way back would choose (same tie order), so both equal dtw()'s exactly, in
/// O(Ta Tb) time and O(Tb) memory (M2 on 3 x 20 000 samples needed 3.2 GB with the full matrix).
struct DtwDistance {
  double cost = 0.0;
  Eigen::Index path_length = 0;
};
DtwDistance dtw_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace mimic
