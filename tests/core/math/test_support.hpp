// Shared helpers of the core/math tests: random SPD matrices, Gaussian and HMM samplers,
// matching of estimated to true components, and the brute-force HMM enumerations.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "core/math/gaussian.hpp"
#include "core/math/hmm.hpp"

namespace mimic::math::testing {

inline Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < cols; ++c) {
    for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = normal(rng);
  }
  return m;
}

/// A random symmetric positive definite d x d matrix, eigenvalues >= `floor`.
inline Eigen::MatrixXd random_spd(Eigen::Index d, std::mt19937_64& rng, double floor = 0.1) {
  const Eigen::MatrixXd a = random_matrix(d, d, rng);
  return a * a.transpose() / static_cast<double>(d) + floor * Eigen::MatrixXd::Identity(d, d);
}

/// GMR's A = Σ^ẋx (Σ^x)⁻¹ of a Gaussian over [x; ẋ].
inline Eigen::MatrixXd state_regression_of(const Gaussian& g) {
  const Eigen::Index D = g.mean.size() / 2;
  return g.covariance.topLeftCorner(D, D)
      .llt()
      .solve(g.covariance.topRightCorner(D, D))
      .transpose();
}

/// n samples of N(g.mean, g.covariance): d x n.
inline Eigen::MatrixXd sample(const Gaussian& g, Eigen::Index n, std::mt19937_64& rng) {
  const Eigen::MatrixXd L = g.covariance.llt().matrixL();
  return (L * random_matrix(g.mean.size(), n, rng)).colwise() + g.mean;
}

/// Index drawn from a discrete distribution p.
inline int draw(const Eigen::VectorXd& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double target = u(rng) * p.sum();
  double cumulative = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    cumulative += p[i];
    if (target < cumulative) return static_cast<int>(i);
  }
  return static_cast<int>(p.size() - 1);
}

/// One sequence of T samples from the HMM (d x T); the state path goes to `path` if given.
inline Eigen::MatrixXd sample_hmm(const Hmm& hmm, Eigen::Index T, std::mt19937_64& rng,
                                  std::vector<int>* path = nullptr) {
  const Eigen::Index d = hmm.states.front().mean.size();
  Eigen::MatrixXd x(d, T);
  int s = draw(hmm.prior, rng);
  for (Eigen::Index t = 0; t < T; ++t) {
    if (t > 0) s = draw(hmm.transition.row(s).transpose(), rng);
    if (path != nullptr) path->push_back(s);
    x.col(t) = sample(hmm.states[s], 1, rng);
  }
  return x;
}

/// perm[k] = index of the estimated mean closest to true mean k (minimising the total
/// distance over all permutations; K is small).
inline std::vector<int> match(const std::vector<Eigen::VectorXd>& truth,
                              const std::vector<Eigen::VectorXd>& estimate) {
  std::vector<int> perm(truth.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<int> best = perm;
  double best_cost = INFINITY;
  do {
    double cost = 0.0;
    for (size_t k = 0; k < truth.size(); ++k) cost += (truth[k] - estimate[perm[k]]).norm();
    if (cost < best_cost) {
      best_cost = cost;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

/// A 3-state, 2-D HMM with well-separated states (means 10 apart, unit-scale covariances).
inline Hmm three_state_hmm() {
  Hmm hmm;
  hmm.prior = Eigen::Vector3d(0.5, 0.3, 0.2);
  hmm.transition.resize(3, 3);
  hmm.transition << 0.90, 0.08, 0.02,  //
      0.05, 0.85, 0.10,                //
      0.10, 0.05, 0.85;
  Eigen::Matrix2d c0, c1, c2;
  c0 << 1.0, 0.3, 0.3, 0.5;
  c1 << 0.6, -0.2, -0.2, 0.8;
  c2 << 0.4, 0.0, 0.0, 1.2;
  hmm.states = {Gaussian{Eigen::Vector2d(0.0, 0.0), c0}, Gaussian{Eigen::Vector2d(10.0, 0.0), c1},
                Gaussian{Eigen::Vector2d(0.0, 10.0), c2}};
  return hmm;
}

/// Calls f(path) for every state path of length T over K states.
template <typename F>
void for_each_path(int K, int T, F&& f) {
  std::vector<int> path(static_cast<size_t>(T), 0);
  while (true) {
    f(path);
    int t = T - 1;
    while (t >= 0 && ++path[t] == K) path[t--] = 0;
    if (t < 0) return;
  }
}

/// Joint probability of a path and the observations, from the densities b = exp(log_b).
inline double path_probability(const Eigen::VectorXd& prior, const Eigen::MatrixXd& transition,
                               const Eigen::MatrixXd& log_b, const std::vector<int>& path,
                               size_t length) {
  double p = prior[path[0]] * std::exp(log_b(path[0], 0));
  for (size_t t = 1; t < length; ++t) {
    p *= transition(path[t - 1], path[t]) * std::exp(log_b(path[t], static_cast<Eigen::Index>(t)));
  }
  return p;
}

/// Expect h_{t} >= h_{t-1} - tol |h_{t-1}| along an EM history.
inline void expect_non_decreasing(const std::vector<double>& history, double relative_tol) {
  for (size_t i = 1; i < history.size(); ++i) {
    EXPECT_GE(history[i], history[i - 1] - relative_tol * std::abs(history[i - 1]))
        << "iteration " << i << ": " << history[i - 1] << " -> " << history[i];
  }
}

}  // namespace mimic::math::testing
