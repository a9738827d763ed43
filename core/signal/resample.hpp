// Linear resampling of a trajectory to another number of samples, on a uniform normalised
// time u in [0, 1] (sample k of T sits at u = k / (T - 1)). Used by metric M1 (Sec. III-C)
// when a demonstration and a reproduction differ in length, and by plots.
#pragma once

#include <Eigen/Core>

namespace mimic {

/// x: D x T (T >= 1). Returns D x new_length (new_length >= 1); the first and last samples
/// are kept exactly; new_length = 1 returns the first sample; T = 1 repeats its only sample.
/// Throws mimic::Error (argument) if T = 0 or new_length < 1.
Eigen::MatrixXd resample_linear(const Eigen::MatrixXd& x, Eigen::Index new_length);

}  // namespace mimic
