// A rollout against the demonstration it started from, over the time that demonstration took
// (issue 11: the held-out metrics; lasa-reference.md). The paper's M1 (metrics.hpp) stretches
// every demonstration to the reproduction's length, so a rollout run three times as long as
// the demonstrations is compared at the wrong phase; here the rollout is read at the
// demonstration's own times t_k - t_0 instead, however long it ran:
//   M1 = 1/n Σ_k ||x'(t_k - t_0) - x_k||       over the n samples the rollout's time covers
//   M2 = DTW(x'(t_· - t_0), x) / path length    the same samples, DTW-aligned (dtw.hpp)
//   M3 = metric_m3 of the rollout's own samples in [0, t_{T-1} - t_0]
//   DTWD = DTW(x'', x), the sum along the path (LPV-DS's DTWD, not normalised)
//   SEA = swept_error_area(x'(t_· - t_0), x)    (swept_area.hpp)
// x'(τ) is the rollout interpolated linearly between its samples.
//
// Choices:
// - DTWD compares the whole motion, not just the demonstration's duration: x'' is the rollout
//   up to where it comes to rest (motion_end below; ds-opt stops its rollouts at rest),
//   resampled at the demonstration's median sample interval so that the sum does not grow
//   with the control rate.
// - Rest: from the first sample after which the speed stays below `rest_speed` to the end (a
//   rollout that slows down at a stroke's reversal and moves on has not come to rest).
#pragma once

#include <Eigen/Core>

#include "core/signal/demonstration.hpp"

namespace mimic {

/// A rollout's kept samples: times from 0 (strictly increasing), positions and velocities.
struct RolloutTrack {
  const Eigen::VectorXd& t;         ///< T
  const Eigen::MatrixXd& position;  ///< D x T
  const Eigen::MatrixXd& velocity;  ///< D x T
};

struct DemoComparison {
  double m1 = 0.0, m2 = 0.0, m3 = 0.0;  ///< M3 NaN when fewer than 4 samples cover the duration
  double dtwd = 0.0, sea = 0.0;
  Eigen::Index compared_samples = 0;  ///< n: the demonstration's samples the rollout covers
  bool covers_duration = false;       ///< the rollout ran at least as long as the demonstration
};

/// x(τ) at each of `times`, interpolated linearly between the samples (t, x) and held at the
/// ends outside them. t: T >= 1 increasing; x: D x T.
Eigen::MatrixXd sample_at(const Eigen::VectorXd& t, const Eigen::MatrixXd& x,
                          const Eigen::VectorXd& times);

/// The first sample from which ||v_k|| < rest_speed to the end; T when the last is not at rest.
Eigen::Index motion_end(const Eigen::MatrixXd& velocity, double rest_speed);

/// Throws mimic::Error (argument) for an empty rollout or demonstration, a dimension mismatch,
/// or a rest speed that is not finite and >= 0.
DemoComparison compare_with_demonstration(const RolloutTrack& rollout, const Demonstration& demo,
                                          double rest_speed);

}  // namespace mimic
