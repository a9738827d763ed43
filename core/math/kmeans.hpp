// k-means clustering (Lloyd's algorithm with k-means++ seeding): the initialisation of the GMM
// and of the HMM states (Sec. II: "initialised by k-means").
//
// Deterministic: the seeding draws from std::mt19937_64(seed), and the uniform numbers are
// derived from its raw 64-bit output (not std::uniform_*_distribution, whose algorithm differs
// between standard libraries), so the same seed gives the same clusters everywhere.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace mimic::math {

struct KMeansResult {
  Eigen::MatrixXd centers;  ///< d x K; each center is the mean of the samples labelled with it
  std::vector<int> labels;  ///< N, in [0, K)
  int iterations = 0;       ///< assignment passes performed
};

/// k-means++ seeding: the first center is a uniformly drawn sample, each next one a sample drawn
/// with probability proportional to its squared distance to the nearest chosen center.
/// data: d x N; returns d x K. Throws mimic::Error (argument) if K < 1 or K > N, (numeric) for
/// non-finite data.
Eigen::MatrixXd kmeans_plus_plus(const Eigen::MatrixXd& data, int K, uint64_t seed);

/// Lloyd iterations from the given centers (d x K) until no label changes or max_iterations.
/// Ties go to the lower index. A cluster left empty by an assignment is re-seeded with the
/// sample farthest from its own center (taken from a cluster with more than one member), so
/// every cluster of the result has at least one member.
KMeansResult kmeans(const Eigen::MatrixXd& data, const Eigen::MatrixXd& initial_centers,
                    int max_iterations = 100);

/// kmeans_plus_plus(data, K, seed) followed by Lloyd iterations. data: d x N.
/// Throws mimic::Error naming K and N when K > N.
KMeansResult kmeans(const Eigen::MatrixXd& data, int K, uint64_t seed, int max_iterations = 100);

/// data (d x N) with every row divided by its standard deviation (rows with a deviation below
/// 1e-12 times the largest are left as they are), so that k-means distances weigh each
/// dimension alike: on [x; ẋ] the velocities would otherwise dominate the positions.
Eigen::MatrixXd standardized_rows(const Eigen::MatrixXd& data);

}  // namespace mimic::math
