// How well a learned field f(x) matches the demonstrated velocities on the demonstration's own
// points, without a rollout (lasa-reference.md, the protocol of ds-opt's evaluate_SEDS.m):
//   velocity RMSE = 1/T Σ_k sqrt(||f(x_k) - ẋ_k||² / D)
//   ė             = 1/T Σ_k |1 - f(x_k)ᵀ ẋ_k / (||f(x_k)|| ||ẋ_k||)|      (direction error)
//
// Choice: a sample where f(x_k) or ẋ_k is zero has no direction; ė leaves it out (it averages
// over the others, `direction_samples` of them; NaN when none is left), the RMSE keeps it.
#pragma once

#include <Eigen/Core>

namespace mimic {

struct VelocityError {
  double rmse = 0.0;             ///< in the data's units per second
  double direction_error = 0.0;  ///< ė, in [0, 2]
  Eigen::Index direction_samples = 0;
};

/// field, demonstrated: D x T each (T >= 1, finite). Throws mimic::Error (argument) otherwise.
VelocityError velocity_error(const Eigen::MatrixXd& field, const Eigen::MatrixXd& demonstrated);

}  // namespace mimic
