#include "core/math/kmeans.hpp"

#include <algorithm>
#include <limits>
#include <random>
#include <string>

#include "core/common/error.hpp"

namespace mimic::math {
namespace {

/// Uniform in [0, 1) from the top 53 bits of one mt19937_64 draw (portable across libraries).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void check_data(const Eigen::MatrixXd& data, const char* who) {
  if (data.rows() == 0 || data.cols() == 0) {
    throw Error(std::string(who) + ": data is empty", ErrorKind::argument);
  }
  if (!data.allFinite()) {
    for (Eigen::Index n = 0; n < data.cols(); ++n) {
      if (!data.col(n).allFinite()) {
        throw Error(std::string(who) + ": sample " + std::to_string(n) +
                        " has a non-finite (NaN or inf) entry",
                    ErrorKind::numeric);
      }
    }
  }
}

void check_k(const Eigen::MatrixXd& data, int K, const char* who) {
  if (K < 1) {
    throw Error(std::string(who) + ": K = " + std::to_string(K) + " (need K >= 1)",
                ErrorKind::argument);
  }
  if (K > data.cols()) {
    throw Error(std::string(who) + ": K = " + std::to_string(K) + " clusters requested but only " +
                    std::to_string(data.cols()) + " samples (need K <= N)",
                ErrorKind::argument);
  }
}

}  // namespace

Eigen::MatrixXd kmeans_plus_plus(const Eigen::MatrixXd& data, int K, uint64_t seed) {
  check_data(data, "kmeans");
  check_k(data, K, "kmeans");
  const Eigen::Index N = data.cols();
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd centers(data.rows(), K);
  auto draw_index = [&](double u) {
    return std::min<Eigen::Index>(N - 1, static_cast<Eigen::Index>(u * static_cast<double>(N)));
  };
  centers.col(0) = data.col(draw_index(uniform01(rng)));
  Eigen::VectorXd nearest = (data.colwise() - centers.col(0)).colwise().squaredNorm().transpose();
  for (int k = 1; k < K; ++k) {
    const double total = nearest.sum();
    Eigen::Index pick = 0;
    if (total > 0.0) {
      const double target = uniform01(rng) * total;
      double cumulative = 0.0;
      pick = -1;
      for (Eigen::Index n = 0; n < N; ++n) {
        if (nearest[n] <= 0.0) continue;
        cumulative += nearest[n];
        pick = n;
        if (cumulative > target) break;
      }
    } else {
      pick = draw_index(uniform01(rng));  // every sample coincides with a center
    }
    centers.col(k) = data.col(pick);
    nearest =
        nearest.cwiseMin((data.colwise() - centers.col(k)).colwise().squaredNorm().transpose());
  }
  return centers;
}

KMeansResult kmeans(const Eigen::MatrixXd& data, const Eigen::MatrixXd& initial_centers,
                    int max_iterations) {
  check_data(data, "kmeans");
  const int K = static_cast<int>(initial_centers.cols());
  check_k(data, K, "kmeans");
  if (initial_centers.rows() != data.rows()) {
    throw Error("kmeans: centers have " + std::to_string(initial_centers.rows()) +
                    " rows but data has " + std::to_string(data.rows()),
                ErrorKind::argument);
  }
  if (max_iterations < 1) {
    throw Error("kmeans: max_iterations = " + std::to_string(max_iterations) + " (need >= 1)",
                ErrorKind::argument);
  }
  const Eigen::Index N = data.cols();
  KMeansResult result;
  result.centers = initial_centers;
  result.labels.assign(static_cast<size_t>(N), -1);
  Eigen::VectorXd distance(N);  // squared distance of each sample to its own center
  std::vector<int> counts(static_cast<size_t>(K));

  for (int it = 1; it <= max_iterations; ++it) {
    result.iterations = it;
    bool changed = false;
    for (Eigen::Index n = 0; n < N; ++n) {
      Eigen::Index best = 0;
      const double best_distance =
          (result.centers.colwise() - data.col(n)).colwise().squaredNorm().minCoeff(&best);
      distance[n] = best_distance;
      if (result.labels[n] != static_cast<int>(best)) {
        result.labels[n] = static_cast<int>(best);
        changed = true;
      }
    }
    std::fill(counts.begin(), counts.end(), 0);
    for (const int label : result.labels) ++counts[label];
    // Empty clusters: move in the farthest sample of a cluster that can spare one.
    for (int k = 0; k < K; ++k) {
      if (counts[k] > 0) continue;
      Eigen::Index farthest = -1;
      for (Eigen::Index n = 0; n < N; ++n) {
        if (counts[result.labels[n]] > 1 && (farthest < 0 || distance[n] > distance[farthest])) {
          farthest = n;
        }
      }
      // K <= N guarantees a donor exists while some cluster is empty.
      --counts[result.labels[farthest]];
      result.labels[farthest] = k;
      counts[k] = 1;
      distance[farthest] = 0.0;
      changed = true;
    }
    if (!changed) break;  // the centers are already the means of these labels
    result.centers.setZero();
    for (Eigen::Index n = 0; n < N; ++n) result.centers.col(result.labels[n]) += data.col(n);
    for (int k = 0; k < K; ++k) result.centers.col(k) /= static_cast<double>(counts[k]);
  }
  return result;
}

KMeansResult kmeans(const Eigen::MatrixXd& data, int K, uint64_t seed, int max_iterations) {
  return kmeans(data, kmeans_plus_plus(data, K, seed), max_iterations);
}

Eigen::MatrixXd standardized_rows(const Eigen::MatrixXd& data) {
  if (data.cols() == 0) return data;
  const Eigen::VectorXd mean = data.rowwise().mean();
  const Eigen::VectorXd sd =
      ((data.colwise() - mean).rowwise().squaredNorm() / static_cast<double>(data.cols()))
          .cwiseSqrt();
  const double largest = sd.maxCoeff();
  Eigen::MatrixXd out = data;
  for (Eigen::Index r = 0; r < data.rows(); ++r)
    if (sd(r) > 1e-12 * largest) out.row(r) /= sd(r);
  return out;
}

}  // namespace mimic::math
