// Synthetic human-like motions for the systematic evaluation (Sec. III-A, Fig. 3 left):
// keypoints X_1..X_K ~ U(0, 1)^D, and a Vector Integration To Endpoint (VITE) system, a
// critically damped mass-spring-damper
//   x_dd = (X - x) kp - x_d kv,   kv = 25, kp = kv^2 / 4,   dt = 0.003 s,
// that starts at the first keypoint at rest and takes the next keypoint as its target every
// 50 iterations, with 50 more iterations at the last keypoint "to let the system converge".
// Each of the M demonstrations (3 in the paper) runs on the keypoints perturbed by N(0, 0.1^2)
// ("N(0, 0.1)" in the paper, read as a standard deviation of 0.1).
//
// Reading of the schedule, and so the sample count: sample 0 is the start X'_1 at rest; the
// target is X'_2 for iterations 1..n, X'_3 for n+1..2n, ..., X'_K for iterations
// (K-2)n+1..(K-1)n, then X'_K again for `settle_steps` iterations. Every iteration adds one
// sample, so
//   T = 1 + (K - 1) * steps_per_keypoint + settle_steps   (= 1 + 3*50 + 50 = 201 by default)
// with t_k = k * dt. Integration is semi-implicit Euler, v += a dt then x += v dt, and the
// velocities stored are the integrator's own v (so x_{k+1} - x_k = v_{k+1} dt exactly).
// With the paper's settings the motion has not fully stopped at the end (the slowest pole of
// the discrete system is 0.969 per step): over seeds 1-5 the final speed is 4-27 % of the
// peak speed. Raise settle_steps for a set that ends at rest.
//
// Random draws (std::mt19937_64(seed), portable mappings of random.hpp): first the K x D
// keypoint coordinates (keypoint by keypoint), then for each demonstration its K x D
// perturbations in the same order.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/signal/demonstration.hpp"

namespace mimic {

struct ViteOptions {
  int dims = 2;       ///< D >= 1
  int demos = 3;      ///< M >= 1
  int keypoints = 4;  ///< K >= 2
  std::uint64_t seed = 1;
  double noise = 0.1;           ///< std of the N(0, noise^2) perturbation of each keypoint, >= 0
  double kv = 25;               ///< damping gain, > 0; kp = kv^2 / 4 (critical damping)
  double dt = 0.003;            ///< s, > 0
  int steps_per_keypoint = 50;  ///< iterations per target, >= 1
  int settle_steps = 50;        ///< additional iterations at the last keypoint, >= 0
};

/// A generated dataset with the keypoints behind it (for plots).
struct ViteDataset {
  DemoSet set;                                  ///< M demonstrations, D x T each
  Eigen::MatrixXd keypoints;                    ///< D x K, the unperturbed keypoints
  std::vector<Eigen::MatrixXd> demo_keypoints;  ///< M of D x K, the perturbed ones used
};

/// Throws mimic::Error (argument) naming the first invalid option.
void validate_vite_options(const ViteOptions& options);

/// T = 1 + (K - 1) * steps_per_keypoint + settle_steps (options validated).
std::int64_t vite_sample_count(const ViteOptions& options);

/// The dataset and its keypoints.
ViteDataset generate_vite_dataset(const ViteOptions& options);

/// The demonstrations only (labels "vite demo m", source describing the options).
DemoSet generate_vite(const ViteOptions& options);

/// The perturbed keypoints of each demonstration (M of D x K), as generate_vite uses them.
std::vector<Eigen::MatrixXd> vite_keypoints(const ViteOptions& options);

}  // namespace mimic
