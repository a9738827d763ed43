// Metrics of imitation performance M1, M2, M3 (Sec. III-C) for a reproduction x' (D x T)
// against the M demonstrations x_m (D x T_m each). M4/M5 (learning and retrieval times)
// are timings, measured by whoever runs the learning.
//
//   M1 = 1/(M T) sum_m sum_t ||x'_t - x_{m,t}||            spatial and temporal accuracy
//   M2 = the same mean distance after DTW alignment         spatial accuracy (the path)
//   M3 = 1/T sum_t ||d^3 x'_t / dt^3||                      smoothness (jerk)
//
// Choices where the paper is silent or loose (it calls M1-M3 "RMS" but writes plain means
// of norms; the formulas are implemented):
// - M1: a demonstration of another length than T is first resampled linearly to T samples
//   on normalised time (core/signal/resample.hpp), i.e. compared at the same phase.
// - M2: for each demonstration, the mean of ||x'_i - x_{m,j}|| over the pairs (i, j) of the
//   DTW warping path (core/math/dtw.hpp), i.e. DTW cost / path length; then the mean over
//   demonstrations. No resampling: DTW aligns different lengths itself.
// - M3: third derivative by the forward third difference
//     j_t = (x_{t+3} - 3 x_{t+2} + 3 x_{t+1} - x_t) / dt^3,   t = 0..T-4,
//   exact for cubics (it estimates the jerk at t + 1.5 dt); the mean of ||j_t|| over these
//   T - 3 valid points (so 1/(T-3), not 1/T). Needs T >= 4.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mimic {

/// reproduction: D x T; demos: M >= 1 of D x T_m (T_m >= 1). Throws mimic::Error (argument)
/// on an empty reproduction or set, or a dimension mismatch.
double metric_m1(const Eigen::MatrixXd& reproduction, const std::vector<Eigen::MatrixXd>& demos);

/// reproduction: D x T; demos: M >= 1 of D x T_m. Errors as metric_m1.
double metric_m2(const Eigen::MatrixXd& reproduction, const std::vector<Eigen::MatrixXd>& demos);

/// reproduction: D x T (T >= 4) sampled every dt > 0 seconds. Throws mimic::Error otherwise.
double metric_m3(const Eigen::MatrixXd& reproduction, double dt);

/// The demonstrations' own jerk, the dashed reference line of Fig. 4: the mean of
/// metric_m3 over the demonstrations (D x T_m each, T_m >= 4).
double mean_demo_jerk(const std::vector<Eigen::MatrixXd>& demos, double dt);

}  // namespace mimic
