// Dynamic Time Warping between two trajectories: the alignment behind metric M2 (Sec. III-C,
// "the reproduced motion is first temporally aligned with the demonstrations through DTW").
//
// Local cost: the Euclidean distance ||a_i - b_j||. Steps (1,0), (0,1), (1,1), no window,
// no slope constraint; the path runs from (0, 0) to (Ta-1, Tb-1) and the cost is the sum of
// the local costs along it (the DTWD of lasa-reference.md). Cumulative costs
//   C(i, j) = ||a_i - b_j|| + min(C(i-1, j-1), C(i-1, j), C(i, j-1))
// in one flat Ta x Tb vector (O(Ta Tb) time and memory). Ties on the way back are broken in
// the order diagonal, then (i-1, j), then (i, j-1), so equal sequences give the diagonal.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace mimic {

struct DtwResult {
  double cost = 0.0;  ///< sum of the local costs along the path
  std::vector<std::pair<Eigen::Index, Eigen::Index>> path;  ///< (i, j) pairs, (0,0) first
};

/// a: D x Ta, b: D x Tb (same D, Ta, Tb >= 1). Throws mimic::Error (argument) otherwise.
DtwResult dtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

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
